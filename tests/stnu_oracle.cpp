#include "stnu_oracle.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "stn/stnu/controllability.hpp"

namespace stn {
inline namespace STN_TICKS {
namespace test {

Network random_stnu(std::mt19937_64& rng, int max_timepoints) {
  const auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Network network;
  const int n = pick(2, max_timepoints);
  for (int v = 0; v < n; ++v) network.timepoints.intern("t" + std::to_string(v));
  // Links end at distinct timepoints and start at lower-numbered ones: no cycle of links.
  std::vector<int> ends;
  for (int v = 1; v < n; ++v) ends.push_back(v);
  std::shuffle(ends.begin(), ends.end(), rng);
  const int links = pick(1, std::min(3, n - 1));
  std::vector<Ticks> hidden(n);
  for (auto& t : hidden) t = pick(0, 20);
  for (int k = 0; k < links; ++k) {
    const auto to = static_cast<TimepointId>(ends[k]);
    const auto from = static_cast<TimepointId>(pick(0, static_cast<int>(to) - 1));
    const Ticks lower = pick(0, 4);
    const Ticks upper = lower + pick(0, 6);
    hidden[to] = hidden[from] + lower + pick(0, static_cast<int>(upper - lower));
    Annotation annotation;
    annotation.contingent = true;
    network.add({from, to, lower, upper}, annotation);
  }
  const int m = pick(1, 2 * n);
  const int slack = pick(0, 6);
  for (int i = 0; i < m; ++i) {
    Constraint c{
        static_cast<TimepointId>(pick(0, n - 1)), static_cast<TimepointId>(pick(0, n - 1)), {}, {}};
    if (c.from == c.to) continue;
    const Ticks gap = hidden[c.to] - hidden[c.from];
    if (pick(0, 2) > 0) c.lower = gap - pick(0, slack);
    if (pick(0, 2) > 0) c.upper = gap + pick(0, slack);
    network.add(c, {});
  }
  return network;
}

Network random_boundary_stnu(std::mt19937_64& rng, int max_timepoints) {
  const auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto network = random_stnu(rng, std::max(3, max_timepoints));
  const auto n = static_cast<int>(network.timepoints.size());
  if (n < 3) return network;
  std::vector<std::size_t> links;
  for (std::size_t c = 0; c < network.constraints.size(); ++c) {
    if (network.is_contingent(c)) links.push_back(c);
  }
  for (int i = pick(1, 2); i > 0; --i) {
    const auto link = network.constraints[links[static_cast<std::size_t>(
        pick(0, static_cast<int>(links.size()) - 1))]];
    const auto x = static_cast<TimepointId>(pick(0, n - 1));
    if (x == link.from || x == link.to) continue;
    const Ticks y_minus_x = *link.upper - *link.lower;
    network.add({x, link.to, Bound{}, y_minus_x}, {});
    const Ticks gap = pick(-4, 8);  // t(X) - t(A) at least gap - 2, at most gap + 2 (either side)
    network.add({link.from, x, pick(0, 1) ? Bound{gap - 2} : Bound{}, Bound{gap + 2}}, {});
  }
  return network;
}

Network random_tiny_stnu(std::mt19937_64& rng) {
  const auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Network network;
  const int links = pick(1, 2);
  const int n = links + pick(1, 3);
  for (int v = 0; v < n; ++v) network.timepoints.intern("t" + std::to_string(v));
  for (int k = 0; k < links; ++k) {  // link k ends at n-1-k and starts at a lower timepoint
    const auto to = static_cast<TimepointId>(n - 1 - k);
    const auto from = static_cast<TimepointId>(pick(0, static_cast<int>(to) - 1));
    const Ticks lower = pick(1, 3);
    Annotation annotation;
    annotation.contingent = true;
    network.add({from, to, lower, lower + pick(0, 3)}, annotation);
  }
  const int m = pick(1, 4);
  for (int i = 0; i < m; ++i) {
    Constraint c{
        static_cast<TimepointId>(pick(0, n - 1)), static_cast<TimepointId>(pick(0, n - 1)), {}, {}};
    if (c.from == c.to) continue;
    const Ticks lower = pick(-4, 4);
    if (pick(0, 2) > 0) c.lower = lower;
    if (pick(0, 2) > 0) c.upper = lower + pick(0, 4);
    network.add(c, {});
  }
  return network;
}

namespace {

/// The game of dc_by_game: a state is the tick and each timepoint's time (or -1: not yet), the
/// times in an array (no allocation per move) and the memo's key the state packed one byte a
/// field.
class Game {
 public:
  static constexpr std::size_t kMaxTimepoints = 7;
  using Times = std::array<int, kMaxTimepoints>;

  Game(const Network& network, int horizon)
      : network_(network), links_(contingent_links(network)), horizon_(horizon) {
    // Every field of a state below 256, and the tick and the times in 64 bits.
    if (network.timepoints.size() > kMaxTimepoints || horizon >= 254)
      throw std::logic_error("dc_by_game: at most 7 timepoints and a horizon below 254");
    link_of_.assign(network.timepoints.size(), -1);
    for (std::size_t k = 0; k < links_.size(); ++k)
      link_of_[links_[k].contingent] = static_cast<int>(k);
  }

  bool executive_wins(int tick, const Times& times) {
    if (!holds(times)) return false;
    const auto n = network_.timepoints.size();
    if (std::all_of(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(n),
                    [](int t) { return t >= 0; }))
      return true;
    if (tick > horizon_) return false;
    auto key = static_cast<std::uint64_t>(tick);
    for (std::size_t v = 0; v < n; ++v) key = key << 8 | static_cast<std::uint64_t>(times[v] + 1);
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
    const auto result = nature_moves(tick, times);
    memo_[key] = result;
    return result;
  }

 private:
  /// Every requirement between timepoints that have run holds.
  bool holds(const Times& times) const {
    for (std::size_t i = 0; i < network_.constraints.size(); ++i) {
      if (network_.is_contingent(i)) continue;
      const auto& c = network_.constraints[i];
      if (times[c.from] < 0 || times[c.to] < 0) continue;
      const Ticks gap = times[c.to] - times[c.from];
      if ((c.lower && gap < *c.lower) || (c.upper && gap > *c.upper)) return false;
    }
    return true;
  }

  /// Nature ends any subset of the links that may end now, and every one that must.
  bool nature_moves(int tick, const Times& times) {
    std::vector<int> may, must;
    for (std::size_t k = 0; k < links_.size(); ++k) {
      const auto& l = links_[k];
      if (times[l.contingent] >= 0 || times[l.activation] < 0) continue;
      const auto ran = tick - times[l.activation];
      if (ran == l.upper)
        must.push_back(static_cast<int>(l.contingent));
      else if (ran >= l.lower)
        may.push_back(static_cast<int>(l.contingent));
    }
    for (unsigned subset = 0; subset < (1U << may.size()); ++subset) {
      auto next = times;
      for (const auto c : must) next[c] = tick;
      for (std::size_t i = 0; i < may.size(); ++i) {
        if ((subset >> i) & 1) next[may[i]] = tick;
      }
      if (!executive_moves(tick, next)) return false;
    }
    return true;
  }

  /// The executive executes some of its timepoints now (having seen nature's move).
  bool executive_moves(int tick, const Times& times) {
    std::vector<int> waiting;
    for (std::size_t v = 0; v < network_.timepoints.size(); ++v) {
      if (times[v] < 0 && link_of_[v] < 0) waiting.push_back(static_cast<int>(v));
    }
    for (unsigned subset = 0; subset < (1U << waiting.size()); ++subset) {
      auto next = times;
      for (std::size_t i = 0; i < waiting.size(); ++i) {
        if ((subset >> i) & 1) next[waiting[i]] = tick;
      }
      if (executive_wins(tick + 1, next)) return true;
    }
    return false;
  }

  const Network& network_;
  std::vector<ContingentLink> links_;
  std::vector<int> link_of_;
  int horizon_;
  std::unordered_map<std::uint64_t, bool> memo_;
};

}  // namespace

bool dc_by_game(const Network& network, int horizon) {
  Game::Times none;
  none.fill(-1);
  return Game(network, horizon).executive_wins(0, none);
}

namespace {

using Cell = std::optional<Wide>;

bool improve(Cell& cell, Wide value) {
  if (cell && *cell <= value) return false;
  cell = value;
  return true;
}

struct Closure {
  std::size_t n;
  std::vector<ContingentLink> links;
  std::vector<std::vector<Cell>> ordinary;  // [x][y]: t(y) - t(x) <= w
  std::vector<std::vector<Cell>> upper;     // [x][k]: x -> A_k labelled C_k

  bool round() {
    bool changed = false;
    for (std::size_t x = 0; x < n; ++x) {
      for (std::size_t y = 0; y < n; ++y) {
        if (!ordinary[x][y]) continue;
        for (std::size_t z = 0; z < n; ++z) {  // no case
          if (ordinary[y][z]) changed |= improve(ordinary[x][z], *ordinary[x][y] + *ordinary[y][z]);
        }
        for (std::size_t k = 0; k < links.size(); ++k) {  // upper case
          if (upper[y][k]) changed |= improve(upper[x][k], *ordinary[x][y] + *upper[y][k]);
        }
      }
    }
    for (std::size_t k = 0; k < links.size(); ++k) {
      const auto a = links[k].activation, c = links[k].contingent;
      const Wide l = links[k].lower;
      for (std::size_t x = 0; x < n; ++x) {  // lower case
        if (ordinary[c][x] && *ordinary[c][x] < 0)
          changed |= improve(ordinary[a][x], l + *ordinary[c][x]);
      }
      for (std::size_t j = 0; j < links.size(); ++j) {  // cross case
        if (j != k && upper[c][j] && *upper[c][j] < 0)
          changed |= improve(upper[a][j], l + *upper[c][j]);
      }
    }
    for (std::size_t x = 0; x < n; ++x) {  // label removal
      for (std::size_t k = 0; k < links.size(); ++k) {
        if (upper[x][k] && *upper[x][k] >= -Wide{links[k].lower})
          changed |= improve(ordinary[x][links[k].activation], *upper[x][k]);
      }
    }
    return changed;
  }

  [[nodiscard]] bool negative_loop() const {
    for (std::size_t x = 0; x < n; ++x) {
      if (ordinary[x][x] && *ordinary[x][x] < 0) return true;
    }
    for (std::size_t k = 0; k < links.size(); ++k) {
      const auto a = links[k].activation;
      if (upper[a][k] && *upper[a][k] < 0) return true;
    }
    return false;
  }

  /// The AllMax projection (upper-case edges as ordinary ones), by Floyd-Warshall.
  [[nodiscard]] bool all_max_consistent() const {
    auto d = ordinary;
    for (std::size_t x = 0; x < n; ++x) {
      for (std::size_t k = 0; k < links.size(); ++k) {
        if (upper[x][k]) improve(d[x][links[k].activation], *upper[x][k]);
      }
    }
    for (std::size_t y = 0; y < n; ++y)
      for (std::size_t x = 0; x < n; ++x)
        for (std::size_t z = 0; z < n; ++z)
          if (d[x][y] && d[y][z]) improve(d[x][z], *d[x][y] + *d[y][z]);
    for (std::size_t x = 0; x < n; ++x) {
      if (d[x][x] && *d[x][x] < 0) return false;
    }
    return true;
  }
};

}  // namespace

bool dc_by_closure(const Network& network) {
  const auto n = network.timepoints.size();
  Closure closure{
      n, contingent_links(network), std::vector<std::vector<Cell>>(n, std::vector<Cell>(n)), {}};
  closure.upper.assign(n, std::vector<Cell>(closure.links.size()));
  for (std::size_t i = 0; i < network.constraints.size(); ++i) {
    const auto& c = network.constraints[i];
    if (c.upper) improve(closure.ordinary[c.from][c.to], Wide{*c.upper});
    if (c.lower) improve(closure.ordinary[c.to][c.from], -Wide{*c.lower});
  }
  for (std::size_t k = 0; k < closure.links.size(); ++k)
    improve(closure.upper[closure.links[k].contingent][k], -Wide{closure.links[k].upper});
  // The rules only tighten edges, by sums of the input's weights; on a DC network they stop
  // (Morris & Muscettola 2005), on one that is not a negative loop appears.
  for (int rounds = 0; closure.round(); ++rounds) {
    if (closure.negative_loop()) return false;
    if (rounds > 100000) throw std::logic_error("the closure does not stop");
  }
  return !closure.negative_loop() && closure.all_max_consistent();
}

namespace {

/// The contingent timepoints' durations at vertex `mask` (bit k: link k at its upper bound),
/// as offsets of each timepoint from its chain's root; and each timepoint's root.
struct Outcome {
  std::vector<Ticks> offset;
  std::vector<TimepointId> root;
};

Outcome outcome(const Network& network, const std::vector<ContingentLink>& links, unsigned mask) {
  const auto n = network.timepoints.size();
  Outcome o{std::vector<Ticks>(n, 0), std::vector<TimepointId>(n)};
  for (TimepointId v = 0; v < n; ++v) o.root[v] = v;
  // Links start at lower-numbered timepoints in random_stnu; in general, repeat until stable.
  for (std::size_t pass = 0; pass <= links.size(); ++pass) {
    for (std::size_t k = 0; k < links.size(); ++k) {
      const auto& link = links[k];
      o.offset[link.contingent] =
          o.offset[link.activation] + ((mask >> k) & 1 ? link.upper : link.lower);
      o.root[link.contingent] = o.root[link.activation];
    }
  }
  return o;
}

}  // namespace

bool sc_by_vertices(const Network& network) {
  const auto links = contingent_links(network);
  Network tightened;
  tightened.timepoints = network.timepoints;
  for (unsigned mask = 0; mask < (1U << links.size()); ++mask) {
    const auto o = outcome(network, links, mask);
    for (std::size_t i = 0; i < network.constraints.size(); ++i) {
      if (network.is_contingent(i)) continue;
      const auto& c = network.constraints[i];
      // t(to) - t(from) = t(root to) - t(root from) + offset(to) - offset(from)
      const auto shift = o.offset[c.to] - o.offset[c.from];
      Constraint t{o.root[c.from], o.root[c.to], {}, {}};
      if (c.lower) t.lower = *c.lower - shift;
      if (c.upper) t.upper = *c.upper - shift;
      if (t.from == t.to) {
        if ((t.lower && *t.lower > 0) || (t.upper && *t.upper < 0)) return false;
        continue;
      }
      tightened.add(t);
    }
  }
  return !floyd_warshall(tightened).negative_cycle;
}

bool schedule_works_for_every_outcome(const Network& network, const std::vector<Ticks>& schedule) {
  const auto links = contingent_links(network);
  for (unsigned mask = 0; mask < (1U << links.size()); ++mask) {
    const auto o = outcome(network, links, mask);
    for (std::size_t i = 0; i < network.constraints.size(); ++i) {
      if (network.is_contingent(i)) continue;
      const auto& c = network.constraints[i];
      const auto gap =
          schedule[o.root[c.to]] + o.offset[c.to] - schedule[o.root[c.from]] - o.offset[c.from];
      if ((c.lower && gap < *c.lower) || (c.upper && gap > *c.upper)) return false;
    }
  }
  return true;
}

}  // namespace test
}  // namespace STN_TICKS
}  // namespace stn
