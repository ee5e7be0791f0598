#pragma once
/// Reading a network from any format stn knows, detected from the content.

#include <string>
#include <string_view>
#include <vector>

#include "stn/error.hpp"
#include "stn/input.hpp"
#include "stn/network.hpp"

namespace stn {

enum class Format { automatic, json, dimacs };

/// A network and the warnings met while reading it (unknown keys, ...), each with its place.
struct ParseResult {
  Network network;
  std::vector<Error> warnings;
};

/// The format of `text` from its first significant character; throws on empty input.
[[nodiscard]] Format detect_format(std::string_view text);

/// Parses `input` in `format`; errors and warnings carry the input's name and the place.
[[nodiscard]] ParseResult read_network(const Input& input, Format format = Format::automatic);

/// "json" or "dimacs" to a Format; throws stn::Error for other names.
[[nodiscard]] Format parse_format_name(std::string_view name);

}  // namespace stn
