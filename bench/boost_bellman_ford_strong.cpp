// Peer, as strong as a good engineer writes it with the Boost Graph Library: the file read in
// one read(), parsed with from_chars, a compressed_sparse_row_graph built from the unsorted
// arcs, and bellman_ford_shortest_paths with every distance starting at 0 (the answer of a
// virtual source joined to every node by weight 0, without its n arcs or its first pass), no
// predecessor map. Prints "consistent" or "inconsistent" like `stn check`.
#include <boost/graph/bellman_ford_shortest_paths.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <cstdio>

#include "dimacs_input.hpp"

struct Weight {
  long long value;
};
using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Weight>;

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto input = read_dimacs_file_once(argv[1]);
  std::vector<std::pair<int, int>> edges;
  std::vector<Weight> weights;
  edges.reserve(input.arcs.size());
  weights.reserve(input.arcs.size());
  for (const auto& a : input.arcs) edges.emplace_back(a.from, a.to), weights.push_back({a.weight});
  const Graph g(boost::edges_are_unsorted_multi_pass, edges.begin(), edges.end(), weights.data(),
                input.nodes);
  std::vector<long long> distance(input.nodes, 0);
  const bool ok = boost::bellman_ford_shortest_paths(
      g, input.nodes,
      boost::weight_map(boost::get(&Weight::value, g))
          .distance_map(boost::make_iterator_property_map(distance.begin(),
                                                          boost::get(boost::vertex_index, g))));
  std::puts(ok ? "consistent" : "inconsistent");
  return ok ? 0 : 1;
}
