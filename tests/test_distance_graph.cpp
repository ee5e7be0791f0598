#include <doctest/doctest.h>

#include "oracle.hpp"
#include "stn/distance_graph.hpp"

using namespace stn;

TEST_CASE("distance_graph::distance_graph") {
  const auto network =
      test::make_network({{"A", "B", "1", "10"}, {"B", "C", "-", "4"}, {"C", "A", "-2", "-"}});
  const auto graph = distance_graph(network);
  REQUIRE(graph.size() == 3);
  CHECK(graph.arcs.size() == 4);
  // A: upper of #0 (A->B 10); B: lower of #0 (B->A -1), upper of #1 (B->C 4); C: lower of #2 (A->C
  // 2).
  const auto out_a = graph.out(0);
  REQUIRE(out_a.size() == 2);
  CHECK(out_a[0].head == 1);
  CHECK(out_a[0].weight == 10);
  CHECK_FALSE(out_a[0].source.is_lower());
  CHECK(out_a[1].head == 2);
  CHECK(out_a[1].weight == 2);
  CHECK(out_a[1].source.constraint() == 2);
  CHECK(out_a[1].source.is_lower());
  CHECK(graph.out(1).size() == 2);
  CHECK(graph.out(2).empty());
}

TEST_CASE("distance_graph::reversed") {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 200; ++round) {
    const auto network = test::random_network(rng, {});
    const auto graph = distance_graph(network);
    const auto back = reversed(graph);
    REQUIRE(back.arcs.size() == graph.arcs.size());
    // Every arc tail->head appears under head in the reversed graph, with the same source.
    for (TimepointId tail = 0; tail < graph.size(); ++tail) {
      for (const auto& arc : graph.out(tail)) {
        bool found = false;
        for (const auto& in : back.out(arc.head)) {
          found = found || (in.head == tail && in.source.packed == arc.source.packed &&
                            in.weight == arc.weight);
        }
        CHECK(found);
      }
    }
  }
}
