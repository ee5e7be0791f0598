#pragma once
/// "Did you mean": the nearest of some names to a misspelt one.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stn {

/// The candidate that is `word` in other capitals, else the one nearest to it by edit distance
/// (insertions, deletions, substitutions and swaps of neighbours) when it is near enough to be
/// what was meant: at most 2 edits, and fewer than half of the word's length.
[[nodiscard]] std::optional<std::string> nearest(std::string_view word,
                                                 const std::vector<std::string>& candidates);

/// " (did you mean X?)" for the nearest candidate, or nothing.
[[nodiscard]] std::string did_you_mean(std::string_view word,
                                       const std::vector<std::string>& candidates);

}  // namespace stn
