// Peer: LEMON's BellmanFord with every node a source at distance 0 (the virtual source).
#include <lemon/bellman_ford.h>
#include <lemon/static_graph.h>
#include <cstdio>

#include "dimacs_input.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto input = read_dimacs_file(argv[1]);
  std::vector<std::pair<int, int>> arcs;
  std::vector<std::size_t> order(input.arcs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // StaticDigraph wants arcs sorted by source.
  std::sort(order.begin(), order.end(),
            [&](auto x, auto y) { return input.arcs[x].from < input.arcs[y].from; });
  for (const auto i : order) arcs.emplace_back(input.arcs[i].from, input.arcs[i].to);
  lemon::StaticDigraph g;
  g.build(input.nodes, arcs.begin(), arcs.end());
  lemon::StaticDigraph::ArcMap<long long> weight(g);
  for (std::size_t k = 0; k < order.size(); ++k)
    weight[g.arc(static_cast<int>(k))] = input.arcs[order[k]].weight;
  lemon::BellmanFord<lemon::StaticDigraph, lemon::StaticDigraph::ArcMap<long long>> bf(g, weight);
  bf.init(0);
  for (lemon::StaticDigraph::NodeIt v(g); v != lemon::INVALID; ++v) bf.addSource(v, 0);
  const bool ok = bf.checkedStart();
  std::puts(ok ? "consistent" : "inconsistent");
  return ok ? 0 : 1;
}
