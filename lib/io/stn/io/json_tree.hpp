#pragma once
/// A small JSON tree that keeps what the plan compiler needs: each value's place and each
/// number's exact text. Built iteratively through nlohmann-json's SAX interface.

#include <string>
#include <string_view>
#include <vector>

#include "stn/base/tick_width.hpp"

namespace stn {
inline namespace STN_TICKS {

struct JsonNode {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  std::string text;                ///< a number's text, a string's value, "true"/"false"
  std::vector<std::string> keys;   ///< an object's keys, parallel to children
  std::vector<JsonNode> children;  ///< an array's items or an object's values
  std::size_t offset = 0;          ///< where the value starts in the whole input

  /// The member named `key`, or nullptr.
  [[nodiscard]] const JsonNode* member(std::string_view key) const;
  /// "a string", "an array", ... for messages.
  [[nodiscard]] const char* what() const;
};

/// Parses `text`, which stands at `offset` in the whole input `whole`. Throws stn::Error with
/// the place (in `whole`) on bad JSON or nesting deeper than `max_depth`.
[[nodiscard]] JsonNode parse_json_tree(std::string_view whole, std::size_t offset,
                                       std::size_t length, std::size_t max_depth = 64);

/// The common case of a request, without the general parser: `text` when it is one object
/// whose members are strings of printable ASCII without escapes, numbers, true, false, null,
/// or arrays of those, with spaces or tabs between tokens. Then `out` is the tree that
/// parse_json_tree(text, 0, text.size()) builds, and the answer true; for anything else false
/// (`out` is then unspecified), and parse_json_tree reads it, or says what is wrong with it.
/// `out` may hold an earlier tree: its storage is reused.
[[nodiscard]] bool parse_flat_json_tree(std::string_view text, JsonNode& out);

}  // namespace STN_TICKS
}  // namespace stn
