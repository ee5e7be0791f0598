#include "oracle.hpp"

namespace stn::test {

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
  for (std::size_t i = 0; i < n; ++i) oracle.negative_cycle = oracle.negative_cycle || *oracle.d[i][i] < 0;
  return oracle;
}

Network random_network(std::mt19937_64& rng, const RandomOptions& options) {
  const auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Network network;
  const int n = pick(1, options.max_timepoints);
  for (int v = 0; v < n; ++v) network.timepoints.intern("t" + std::to_string(v));
  network.decimals = options.decimals && pick(0, 1) == 1 ? 1 : 0;
  const int scale = network.decimals == 1 ? 10 : 1;
  std::vector<Ticks> hidden(n);
  for (auto& t : hidden) t = pick(0, 30 * scale);
  const int m = pick(0, 3 * n);
  for (int i = 0; i < m; ++i) {
    Constraint c{static_cast<TimepointId>(pick(0, n - 1)), static_cast<TimepointId>(pick(0, n - 1)), {}, {}};
    if (options.consistent) {
      const Ticks gap = hidden[c.to] - hidden[c.from];
      const bool equal = options.rigid && pick(0, 2) == 0;
      if (equal || pick(0, 3) > 0) c.lower = gap - (equal ? 0 : pick(0, 5 * scale));
      if (equal || pick(0, 3) > 0) c.upper = gap + (equal ? 0 : pick(0, 5 * scale));
    } else {
      const Ticks a = pick(-20 * scale, 20 * scale), b = pick(-20 * scale, 20 * scale);
      if (pick(0, 3) > 0) c.lower = std::min(a, b);
      if (pick(0, 3) > 0) c.upper = std::max(a, b);
    }
    network.add(c);
  }
  if (pick(0, 1) == 1) network.origin = static_cast<TimepointId>(pick(0, n - 1));
  return network;
}

bool satisfies(const Network& network, const std::vector<Ticks>& times) {
  for (const auto& c : network.constraints) {
    const Ticks gap = times[c.to] - times[c.from];
    if ((c.lower && gap < *c.lower) || (c.upper && gap > *c.upper)) return false;
  }
  return true;
}

Network make_network(const std::vector<std::vector<std::string>>& rows, int decimals) {
  Network network;
  network.decimals = decimals;
  for (const auto& row : rows) {
    const auto bound = [](const std::string& text) -> std::optional<Ticks> {
      if (text == "-") return std::nullopt;
      return std::stoll(text);
    };
    network.add(Constraint{network.timepoints.intern(row[0]), network.timepoints.intern(row[1]), bound(row[2]),
                           bound(row[3])});
  }
  return network;
}

}  // namespace stn::test
