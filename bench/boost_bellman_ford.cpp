// Peer: Boost Graph Library's bellman_ford_shortest_paths from a virtual source joined to
// every node by weight 0. Prints "consistent" or "inconsistent" like `stn check`.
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
  const auto input = read_dimacs_file(argv[1]);
  const int source = input.nodes;
  std::vector<std::pair<int, int>> edges;
  std::vector<Weight> weights;
  edges.reserve(input.arcs.size() + input.nodes);
  for (const auto& a : input.arcs) edges.emplace_back(a.from, a.to), weights.push_back({a.weight});
  for (int v = 0; v < input.nodes; ++v) edges.emplace_back(source, v), weights.push_back({0});
  const Graph g(boost::edges_are_unsorted_multi_pass, edges.begin(), edges.end(), weights.data(),
                input.nodes + 1);
  std::vector<long long> distance(input.nodes + 1, std::numeric_limits<long long>::max());
  std::vector<int> parent(input.nodes + 1);
  distance[source] = 0;
  const bool ok = boost::bellman_ford_shortest_paths(
      g, input.nodes + 1,
      boost::weight_map(boost::get(&Weight::value, g))
          .distance_map(boost::make_iterator_property_map(distance.begin(),
                                                          boost::get(boost::vertex_index, g)))
          .predecessor_map(boost::make_iterator_property_map(parent.begin(),
                                                             boost::get(boost::vertex_index, g))));
  std::puts(ok ? "consistent" : "inconsistent");
  return ok ? 0 : 1;
}
