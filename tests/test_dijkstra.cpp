#include <doctest/doctest.h>

#include <algorithm>

#include "oracle.hpp"
#include "stn/consistency.hpp"
#include "stn/dijkstra.hpp"
#include "stn/error.hpp"

using namespace stn;

TEST_CASE("dijkstra::Dijkstra against the oracle") {
  // From one source and from several at once (start keys of either sign), on reduced weights:
  // the distances are the oracle's, the settled order is by distance, and scratch reused from
  // run to run leaves nothing behind.
  std::mt19937_64 rng(5);
  for (int round = 0; round < 1500; ++round) {
    const auto options = test::consistent_options(round, 2, 3, round % 10 == 0 ? 60 : 10);
    const auto network = test::random_network(rng, options);
    const auto graph = distance_graph(network);
    const auto potential = check_consistency(graph).potential;
    const auto reduced = reduced_weights(graph, potential);
    const auto oracle = test::floyd_warshall(network);
    const auto n = graph.size();
    CAPTURE(round);
    Dijkstra dijkstra(n);
    for (TimepointId s = 0; s < n; ++s) {
      std::vector<std::pair<TimepointId, Ticks>> starts{{s, 0}};
      if (round % 2 == 1) {  // a second source, starting at its own key
        starts.emplace_back(static_cast<TimepointId>(rng() % n),
                            static_cast<Ticks>(rng() % 2001) - 1000);
      }
      dijkstra.run(graph, reduced, starts);
      for (TimepointId v = 0; v < n; ++v) {
        // The oracle's answer: min over starts of key + d(start, v), reduced to v.
        std::optional<test::Wide> expected;
        for (const auto& [start, key] : starts) {
          if (!oracle.d[start][v]) continue;
          const test::Wide reduced_d = key + *oracle.d[start][v] + potential[start] - potential[v];
          expected = expected ? std::min(*expected, reduced_d) : reduced_d;
        }
        REQUIRE(dijkstra.reached(v) == expected.has_value());
        if (expected) CHECK(dijkstra.distance(v) == *expected);
      }
      const auto settled = dijkstra.settled();
      for (std::size_t k = 1; k < settled.size(); ++k)
        CHECK(dijkstra.distance(settled[k - 1]) <= dijkstra.distance(settled[k]));
      // Stopped once a timepoint is settled: the same distances for what it settled, which
      // includes that timepoint, and the next run is not disturbed by what it left queued.
      const auto until = static_cast<TimepointId>(rng() % n);
      std::vector<Ticks> full(n);
      for (const auto v : settled) full[v] = dijkstra.distance(v);
      dijkstra.run(graph, reduced, starts, until);
      const bool reachable = std::find(settled.begin(), settled.end(), until) != settled.end();
      CHECK(dijkstra.settled().size() <= settled.size());
      if (reachable) CHECK(dijkstra.settled().back() == until);
      for (const auto v : dijkstra.settled()) CHECK(dijkstra.distance(v) == full[v]);
    }
  }
}

TEST_CASE("dijkstra::a path of length kTicksMax is an overflow") {
  // kTicksMax marks "unreached": a distance that reaches it must not pass for one.
  Network network;
  network.timepoints.intern("a");
  network.timepoints.intern("b");
  network.add(Constraint{0, 1, std::nullopt, kTicksMax});
  const auto graph = distance_graph(network);
  const auto reduced = reduced_weights(graph, std::vector<Ticks>(2, 0));
  Dijkstra dijkstra(2);
  CHECK_THROWS_AS(dijkstra.run(graph, reduced, 0), Error);
  dijkstra.run(graph, reduced, 1);  // scratch left by the overflow is reset
  CHECK(dijkstra.reached(1));
  CHECK_FALSE(dijkstra.reached(0));
}
