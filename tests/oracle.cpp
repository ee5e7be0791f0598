#include "oracle.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace stn {
inline namespace STN_TICKS {
namespace test {

int scaled(int rounds) {
  static const int divisor = [] {
    const char* text = std::getenv("STN_TEST_SCALE");
    const int value = text != nullptr ? std::atoi(text) : 1;
    return value > 1 ? value : 1;
  }();
  return std::max(1, rounds / divisor);
}

Oracle floyd_warshall(const Network& network) {
  const auto n = network.timepoints.size();
  Oracle oracle;
  oracle.d.assign(n, std::vector<std::optional<Wide>>(n));
  for (std::size_t i = 0; i < n; ++i) oracle.d[i][i] = 0;
  const auto relax = [&](std::size_t i, std::size_t j, Wide w) {
    if (!oracle.d[i][j] || w < *oracle.d[i][j]) oracle.d[i][j] = w;
  };
  for (const auto& c : network.constraints) {
    if (c.upper) relax(c.from, c.to, *c.upper);
    if (c.lower) relax(c.to, c.from, -static_cast<Wide>(*c.lower));
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (oracle.d[i][k] && oracle.d[k][j]) relax(i, j, *oracle.d[i][k] + *oracle.d[k][j]);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    oracle.negative_cycle = oracle.negative_cycle || *oracle.d[i][i] < 0;
  return oracle;
}

RandomOptions consistent_options(int round, int rigid_every, int decimals_every,
                                 int max_timepoints) {
  RandomOptions options;
  options.consistent = true;
  options.rigid = round % rigid_every == 0;
  options.decimals = round % decimals_every == 0;
  options.max_timepoints = max_timepoints;
  return options;
}

Network random_network(std::mt19937_64& rng, const RandomOptions& options) {
  const auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Network network;
  const int n = pick(1, options.max_timepoints);
  for (int v = 0; v < n; ++v) network.timepoints.intern("t" + std::to_string(v));
  network.decimals = options.decimals && pick(0, 1) == 1 ? 1 : 0;
#ifdef STN_WIDE_TICKS
  const bool doubles = network.decimals == 1 && pick(0, 1) == 1;
  if (doubles) network.decimals = 17;
#else
  constexpr bool doubles = false;
#endif
  const int scale = network.decimals == 1 ? 10 : 1;
  // A number in ticks: an integer of [lo, hi] file units at the network's scale, or (doubles)
  // one as programs print doubles: 15-17 significant digits, below 10^7 in magnitude, of the
  // sign of lo or hi.
  const auto number = [&](int lo, int hi) -> Ticks {
    if (!doubles) return pick(lo * scale, hi * scale);
    const int digits = pick(15, 17);
    const int places = pick(digits - 7, 17);  // value = mantissa * 10^-places < 10^7
    Ticks unit = 1, mantissa_limit = 1;
    for (int k = 0; k < 17 - places; ++k) unit *= 10;
    for (int k = 0; k < digits; ++k) mantissa_limit *= 10;
    const auto magnitude = uniform_ticks(rng, 0, mantissa_limit - 1) * unit;
    return lo < 0 && pick(0, 1) == 1 ? -magnitude : magnitude;
  };
  std::vector<Ticks> hidden(n);
  for (auto& t : hidden) t = number(0, 30);
  const int m = pick(0, 3 * n);
  for (int i = 0; i < m; ++i) {
    Constraint c{
        static_cast<TimepointId>(pick(0, n - 1)), static_cast<TimepointId>(pick(0, n - 1)), {}, {}};
    if (options.consistent) {
      const Ticks gap = hidden[c.to] - hidden[c.from];
      const bool equal = options.rigid && pick(0, 2) == 0;
      if (equal || pick(0, 3) > 0) c.lower = gap - (equal ? 0 : number(0, 5));
      if (equal || pick(0, 3) > 0) c.upper = gap + (equal ? 0 : number(0, 5));
    } else {
      const Ticks a = number(-20, 20), b = number(-20, 20);
      if (pick(0, 3) > 0) c.lower = std::min(a, b);
      if (pick(0, 3) > 0) c.upper = std::max(a, b);
    }
    network.add(c);
  }
  if (pick(0, 1) == 1) network.origin = static_cast<TimepointId>(pick(0, n - 1));
  return network;
}

bool same_distances(const Oracle& a, const Oracle& b) {
  return a.d == b.d;
}

namespace {

/// The arcs of `network`'s distance graph as (from, to, weight) triples.
struct TestArc {
  std::size_t from, to;
  Wide weight;
};
std::vector<TestArc> arcs_of(const Network& network) {
  std::vector<TestArc> arcs;
  for (const auto& c : network.constraints) {
    if (c.upper) arcs.push_back({c.from, c.to, *c.upper});
    if (c.lower) arcs.push_back({c.to, c.from, -static_cast<Wide>(*c.lower)});
  }
  return arcs;
}

using Matrix = std::vector<std::vector<std::optional<Wide>>>;

/// All-pairs shortest paths over the arcs that `use` admits (the empty path included).
template <typename Use>
Matrix closure(std::size_t n, const std::vector<TestArc>& arcs, Use use) {
  Matrix d(n, std::vector<std::optional<Wide>>(n));
  for (std::size_t i = 0; i < n; ++i) d[i][i] = 0;
  for (const auto& a : arcs) {
    if (use(a) && (!d[a.from][a.to] || a.weight < *d[a.from][a.to])) d[a.from][a.to] = a.weight;
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (d[i][k] && d[k][j] && (!d[i][j] || *d[i][k] + *d[k][j] < *d[i][j]))
          d[i][j] = *d[i][k] + *d[k][j];
      }
    }
  }
  return d;
}

}  // namespace

/// Zero-groups: timepoints joined by arcs of weight 0 both ways are simultaneous, and an
/// executive dispatches them as one event. Returns each timepoint's group leader.
std::vector<std::size_t> zero_groups(std::size_t n, const std::vector<TestArc>& arcs) {
  std::vector<std::size_t> leader(n);
  for (std::size_t v = 0; v < n; ++v) leader[v] = v;
  const auto find = [&](std::size_t v) {
    while (leader[v] != v) v = leader[v] = leader[leader[v]];
    return v;
  };
  for (const auto& a : arcs) {
    for (const auto& b : arcs) {
      if (a.weight == 0 && b.weight == 0 && a.from == b.to && a.to == b.from)
        leader[find(a.from)] = find(a.to);
    }
  }
  for (std::size_t v = 0; v < n; ++v) leader[v] = find(v);
  return leader;
}

bool vee_dispatchable(const Network& network) {
  const auto n = network.timepoints.size();
  const auto arcs = arcs_of(network);
  const auto full = floyd_warshall(network).d;
  const auto group = zero_groups(n, arcs);
  // Inside a zero-group arcs are free in both parts of the path: the group is one event.
  const auto negative = closure(n, arcs, [&](const TestArc& a) {
    return a.weight < 0 || (a.weight == 0 && group[a.from] == group[a.to]);
  });
  const auto non_negative = closure(n, arcs, [](const TestArc& a) { return a.weight >= 0; });
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      std::optional<Wide> vee;
      for (std::size_t x = 0; x < n; ++x) {
        if (negative[a][x] && non_negative[x][b] &&
            (!vee || *negative[a][x] + *non_negative[x][b] < *vee)) {
          vee = *negative[a][x] + *non_negative[x][b];
        }
      }
      if (vee != full[a][b]) return false;
    }
  }
  return true;
}

namespace {

/// The state of a greedy dispatch: windows, executed events and the clock.
struct DispatchState {
  std::vector<std::optional<Wide>> lower, upper;
  std::vector<char> done;
  std::optional<Wide> now;
};

/// The earliest time the zero-group of `leader` could run, and the latest, or nothing.
std::optional<std::pair<Wide, Wide>> group_window(const DispatchState& s,
                                                  const std::vector<std::size_t>& group,
                                                  const std::vector<TestArc>& arcs,
                                                  std::size_t leader,
                                                  std::optional<Wide> deadline) {
  std::optional<Wide> lo = s.now, hi = deadline;
  for (std::size_t v = 0; v < group.size(); ++v) {
    if (group[v] != leader) continue;
    if (s.done[v]) return std::nullopt;
    for (const auto& a : arcs) {
      if (a.from == v && a.weight < 0 && !s.done[a.to] && group[a.to] != leader)
        return std::nullopt;  // not enabled
    }
    if (s.lower[v] && (!lo || *s.lower[v] > *lo)) lo = s.lower[v];
    if (s.upper[v] && (!hi || *s.upper[v] < *hi)) hi = s.upper[v];
  }
  const Wide earliest = lo.value_or(hi ? std::min<Wide>(*hi, 0) : 0);
  if (hi && earliest > *hi) return std::nullopt;
  return std::pair<Wide, Wide>{earliest, hi ? std::min(*hi, earliest + 10) : earliest + 10};
}

}  // namespace

std::optional<std::vector<Ticks>> greedy_dispatch(const Network& network, std::mt19937_64& rng) {
  const auto n = network.timepoints.size();
  const auto arcs = arcs_of(network);
  const auto group = zero_groups(n, arcs);
  DispatchState s{std::vector<std::optional<Wide>>(n),
                  std::vector<std::optional<Wide>>(n),
                  std::vector<char>(n, 0),
                  {}};
  std::vector<Ticks> time(n, 0);
  for (;;) {
    std::optional<Wide> deadline;
    bool all_done = true;
    for (std::size_t v = 0; v < n; ++v) {
      all_done = all_done && s.done[v];
      if (!s.done[v] && s.upper[v] && (!deadline || *s.upper[v] < *deadline)) deadline = s.upper[v];
    }
    if (all_done) return time;
    std::vector<std::pair<std::size_t, std::pair<Wide, Wide>>> candidates;
    for (std::size_t v = 0; v < n; ++v) {
      if (group[v] != v) continue;
      if (const auto window = group_window(s, group, arcs, v, deadline))
        candidates.emplace_back(v, *window);
    }
    if (candidates.empty()) return std::nullopt;
    const auto& [leader, window] =
        candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)];
    const Wide t =
        window.first + static_cast<Wide>(std::uniform_int_distribution<long long>(
                           0, static_cast<long long>(window.second - window.first))(rng));
    s.now = t;
    for (std::size_t v = 0; v < n; ++v) {
      if (group[v] != leader) continue;
      time[v] = static_cast<Ticks>(t);
      s.done[v] = 1;
      for (const auto& a : arcs) {
        if (a.from == v && (!s.upper[a.to] || t + a.weight < *s.upper[a.to]))
          s.upper[a.to] = t + a.weight;
        if (a.to == v && (!s.lower[a.from] || t - a.weight > *s.lower[a.from]))
          s.lower[a.from] = t - a.weight;
      }
    }
    for (std::size_t u = 0; u < n; ++u) {
      if (!s.done[u] && s.lower[u] && s.upper[u] && *s.lower[u] > *s.upper[u]) return std::nullopt;
    }
  }
}

std::string written(const std::function<void(Output&)>& write) {
  char path[] = "/tmp/stn-test-XXXXXX";
  ::close(::mkstemp(path));
  {
    Output out(path);
    write(out);
    out.commit();
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path);
  return text.str();
}

Network make_network(const std::vector<std::vector<std::string>>& rows, int decimals) {
  Network network;
  network.decimals = decimals;
  for (const auto& row : rows) {
    const auto bound = [](const std::string& text) -> std::optional<Ticks> {
      if (text == "-") return std::nullopt;
      const auto parsed = parse_decimal(text);  // tick counts, as integers
      const auto ticks = parsed.value ? checked_scale(parsed.value->mantissa, 0) : std::nullopt;
      if (!ticks || parsed.value->places != 0) throw std::invalid_argument("bad ticks: " + text);
      return *ticks;
    };
    network.add(Constraint{network.timepoints.intern(row[0]), network.timepoints.intern(row[1]),
                           bound(row[2]), bound(row[3])});
  }
  return network;
}

}  // namespace test
}  // namespace STN_TICKS
}  // namespace stn
