#include "stn/apsp.hpp"

#include <algorithm>

#include "stn/dijkstra.hpp"
#include "stn/error.hpp"
#include "stn/parallel.hpp"

namespace stn {

DistanceMatrix::DistanceMatrix(std::uint32_t n) : n_(n), cells_(std::size_t{n} * n, kUnbounded) {}

void DistanceMatrix::set(TimepointId i, TimepointId j, Ticks d) {
  if (d == kUnbounded) throw Error("arithmetic overflow: a distance reaches the int64 limit of ticks");
  cells_[index(i, j)] = d;
}

DistanceMatrix apsp_johnson(const DistanceGraph& graph, const std::vector<Ticks>& potential, unsigned threads) {
  const auto n = graph.size();
  DistanceMatrix matrix(n);
  const auto reduced = reduced_weights(graph, potential);
  threads = thread_count(threads);
  std::vector<Dijkstra> scratch;
  for (unsigned t = 0; t < threads; ++t) scratch.emplace_back(n);
  // Rows are disjoint, so threads write the matrix without locks.
  parallel_for(n, threads, [&](unsigned worker, std::uint32_t source) {
    auto& dijkstra = scratch[worker];
    dijkstra.run(graph, reduced, source);
    const auto shift = negate(potential[source]);
    for (const auto v : dijkstra.settled()) matrix.set(source, v, add(add(dijkstra.distance(v), shift), potential[v]));
  });
  return matrix;
}

namespace {

constexpr std::uint32_t kBlock = 64;

/// Relaxes d[i][j] through k for i in block bi, j in block bj, k in block bk.
void relax_block(std::vector<Ticks>& d, std::uint32_t n, std::uint32_t bi, std::uint32_t bj, std::uint32_t bk,
                 Ticks unbounded) {
  const auto end = [n](std::uint32_t b) { return std::min(n, b + kBlock); };
  for (auto k = bk; k < end(bk); ++k) {
    const Ticks* row_k = &d[std::size_t{k} * n];
    for (auto i = bi; i < end(bi); ++i) {
      Ticks* row_i = &d[std::size_t{i} * n];
      const auto dik = row_i[k];
      if (dik == unbounded) continue;
      for (auto j = bj; j < end(bj); ++j) {
        if (row_k[j] == unbounded) continue;
        Ticks through = 0;
        if (__builtin_add_overflow(dik, row_k[j], &through) || through == unbounded) {
          throw Error("arithmetic overflow: a path length leaves the int64 range of ticks");
        }
        row_i[j] = std::min(row_i[j], through);
      }
    }
  }
}

}  // namespace

DistanceMatrix apsp_floyd_warshall(const DistanceGraph& graph) {
  const auto n = graph.size();
  DistanceMatrix matrix(n);
  auto& d = matrix.cells_;
  for (TimepointId u = 0; u < n; ++u) {
    d[matrix.index(u, u)] = std::min<Ticks>(d[matrix.index(u, u)], 0);
    for (const auto& arc : graph.out(u)) {
      auto& cell = d[matrix.index(u, arc.head)];
      if (arc.weight == DistanceMatrix::kUnbounded) throw Error("arithmetic overflow: a bound reaches the int64 limit");
      cell = std::min(cell, arc.weight);
    }
  }
  // Blocked order: the diagonal block of each round first, then its row and column, then the rest.
  for (std::uint32_t bk = 0; bk < n; bk += kBlock) {
    relax_block(d, n, bk, bk, bk, DistanceMatrix::kUnbounded);
    for (std::uint32_t b = 0; b < n; b += kBlock) {
      if (b == bk) continue;
      relax_block(d, n, bk, b, bk, DistanceMatrix::kUnbounded);
      relax_block(d, n, b, bk, bk, DistanceMatrix::kUnbounded);
    }
    for (std::uint32_t bi = 0; bi < n; bi += kBlock) {
      if (bi == bk) continue;
      for (std::uint32_t bj = 0; bj < n; bj += kBlock) {
        if (bj != bk) relax_block(d, n, bi, bj, bk, DistanceMatrix::kUnbounded);
      }
    }
  }
  return matrix;
}

ApspAlgorithm choose_apsp_algorithm(const DistanceGraph& graph) {
  // Johnson costs about n * m * log n, Floyd-Warshall n^3 with a much smaller constant.
  const double n = graph.size();
  return graph.arcs.size() * 8.0 > n * n ? ApspAlgorithm::floyd_warshall : ApspAlgorithm::johnson;
}

DistanceMatrix apsp(const DistanceGraph& graph, const std::vector<Ticks>& potential, ApspAlgorithm algorithm,
                    unsigned threads) {
  if (algorithm == ApspAlgorithm::automatic) algorithm = choose_apsp_algorithm(graph);
  return algorithm == ApspAlgorithm::johnson ? apsp_johnson(graph, potential, threads) : apsp_floyd_warshall(graph);
}

}  // namespace stn
