#include "stn/base/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace stn {

namespace {

/// Optimal string alignment distance: Levenshtein plus transpositions of neighbours.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::optional<std::string> nearest(std::string_view word,
                                   const std::vector<std::string>& candidates) {
  constexpr std::size_t kMaxLength = 64;  // names longer than this are not typed by hand
  if (word.empty() || word.size() > kMaxLength) return std::nullopt;
  // The same name in other capitals first: a one-letter name has no other near enough.
  const auto folded = [](std::string_view a, std::string_view b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
      return std::tolower(static_cast<unsigned char>(x)) ==
             std::tolower(static_cast<unsigned char>(y));
    });
  };
  for (const auto& candidate : candidates) {
    if (candidate != word && folded(word, candidate)) return candidate;
  }
  std::optional<std::string> best;
  auto allowed = std::min<std::size_t>(2, (word.size() - 1) / 2);
  for (const auto& candidate : candidates) {
    if (candidate.size() > kMaxLength || candidate == word) continue;
    if (const auto distance = edit_distance(word, candidate); distance <= allowed) {
      best = candidate;
      allowed = distance == 0 ? 0 : distance - 1;  // only a nearer one replaces it
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const auto match = nearest(word, candidates);
  return match ? " (did you mean " + *match + "?)" : std::string();
}

}  // namespace stn
