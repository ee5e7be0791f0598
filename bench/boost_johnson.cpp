// Peer: Boost Graph Library's johnson_all_pairs_shortest_paths (or, with --floyd,
// floyd_warshall_all_pairs_shortest_paths) into an n x n matrix; prints a checksum.
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/floyd_warshall_shortest.hpp>
#include <boost/graph/johnson_all_pairs_shortest.hpp>
#include <cstdio>
#include <cstring>

#include "dimacs_input.hpp"

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, long long>>;

int main(int argc, char** argv) {
  const bool floyd = argc == 3 && std::strcmp(argv[1], "--floyd") == 0;
  if (argc != 2 && !floyd) return 2;
  const auto input = read_dimacs_file(argv[argc - 1]);
  Graph g(input.nodes);
  for (const auto& a : input.arcs) boost::add_edge(a.from, a.to, a.weight, g);
  std::vector<std::vector<long long>> d(input.nodes, std::vector<long long>(input.nodes));
  bool ok = true;
  if (floyd) {
    ok = boost::floyd_warshall_all_pairs_shortest_paths(g, d);
  } else {
    ok = boost::johnson_all_pairs_shortest_paths(g, d);
  }
  long long checksum = 0;
  for (const auto& row : d) {
    for (const auto x : row) {
      if (x < std::numeric_limits<long long>::max() / 2) checksum += x;
    }
  }
  std::printf("%s %lld\n", ok ? "consistent" : "inconsistent", checksum);
  return ok ? 0 : 1;
}
