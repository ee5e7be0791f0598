#include "stn/reader.hpp"

#include "stn/dimacs_reader.hpp"
#include "stn/json_reader.hpp"

namespace stn {

Format detect_format(std::string_view text) {
  text.remove_prefix(byte_order_mark(text));
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos)
    throw Error("empty input: expected an STN (JSON or DIMACS)", Place{1, 1});
  switch (text[first]) {
    case '{':
      return Format::json;
    case 'c':
    case 'p':
    case 'a':
    case 'n':
      return Format::dimacs;
    default:
      break;
  }
  throw Error("unrecognized input: expected STN JSON ('{') or DIMACS ('c', 'p' lines)",
              place_at(text, first));
}

ParseResult read_network(const Input& input, Format format) {
  try {
    if (format == Format::automatic) format = detect_format(input.text());
    auto result = format == Format::json ? read_json(input) : read_dimacs(input);
    for (auto& warning : result.warnings)
      warning = Error(warning.message(), warning.place(), input.name());
    return result;
  } catch (const Error& e) {
    throw Error(e.message(), e.place(), input.name());
  }
}

Format parse_format_name(std::string_view name) {
  if (name == "json") return Format::json;
  if (name == "dimacs") return Format::dimacs;
  if (name == "auto") return Format::automatic;
  throw Error("unknown format " + quote_name(name) + " (expected json, dimacs or auto)");
}

}  // namespace stn
