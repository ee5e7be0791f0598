#include "stn/reader.hpp"

#include "stn/constraint_source.hpp"

#include <optional>
#include <string>

#include "stn/dimacs_reader.hpp"
#include "stn/json_reader.hpp"

namespace stn {

namespace {

/// What a file of another tool is, from how it starts, for formats stn does not read yet.
std::optional<std::string> foreign_format(std::string_view start) {
  const auto head = start.substr(0, 4096);
  const auto has = [&](std::string_view word) { return head.find(word) != std::string_view::npos; };
  if (start.starts_with("<")) {
    if (has("<graphml")) return "GraphML (the CSTNU Tool's format)";
    if (has("<tpn")) return "MIT TPN XML";
    if (start.starts_with("<?xml")) return "XML";
  }
  if (start.starts_with("#") && (has("KIND OF NETWORK") || has("Time-Point Names")))
    return "the plain-text format of the CSTNU Tool's generators";
  return std::nullopt;
}

}  // namespace

FileFormat detect_format(std::string_view text) {
  text.remove_prefix(byte_order_mark(text));
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos)
    throw Error("empty input: expected an STN (JSON or DIMACS)", Place{1, 1});
  const auto rest = text.substr(first);
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  const auto word_end =
      rest.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_");
  const auto word = rest.substr(0, word_end);
  const auto after_word = rest.find_first_not_of(" \t\r\n", word.size());
  const auto next = after_word == std::string_view::npos ? '\0' : rest[after_word];
  if (rest[0] == '{') {
    const auto first_inner = rest.find_first_not_of(" \t\r\n", 1);
    const bool block = first_inner != std::string_view::npos &&
                       (rest.substr(first_inner).starts_with("Sequence") ||
                        rest.substr(first_inner).starts_with("Parallel"));
    return block ? FileFormat::rmpl : FileFormat::json;
  }
  if (word.size() == 1 && std::string_view("cpan").find(word[0]) != std::string_view::npos &&
      (rest.size() == 1 || blank(rest[1])))
    return FileFormat::dimacs;
  if (rest[0] == '[' || rest.starts_with("//") || rest.starts_with("/*") ||
      (!word.empty() && next == '('))
    return FileFormat::rmpl;
  if (const auto foreign = foreign_format(rest)) {
    throw Error(
        "this is " + *foreign + ", which this stn does not read yet: expected STN JSON or DIMACS",
        place_at(text, first));
  }
  throw Error("unrecognized input: expected STN JSON ('{') or DIMACS ('c', 'p' lines)",
              place_at(text, first));
}

ParseResult read_network(const Input& input, FileFormat format) {
  try {
    if (format == FileFormat::automatic) format = detect_format(input.text());
    if (format == FileFormat::rmpl)
      throw Error("this is an RMPL plan: compile it first with `stn compile`", Place{1, 1});
    auto result = format == FileFormat::json ? read_json(input) : read_dimacs(input);
    for (auto& warning : result.warnings)
      warning = Error(warning.message(), warning.place(), input.name());
    result.network.source = constraint_source(input, format);
    return result;
  } catch (const Error& e) {
    throw Error(e.message(), e.place(), input.name());
  }
}

}  // namespace stn
