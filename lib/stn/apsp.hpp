#pragma once
/// All-pairs shortest paths of the distance graph: the minimal network, the tightest bound
/// that the plan implies between every two timepoints.

#include <optional>
#include <vector>

#include "stn/distance_graph.hpp"

namespace stn {

/// d(i, j): the tightest `t(j) - t(i) <= d`, or nothing when unbounded. n x n in memory.
class DistanceMatrix {
 public:
  explicit DistanceMatrix(std::uint32_t n);

  [[nodiscard]] std::uint32_t size() const { return n_; }
  [[nodiscard]] std::optional<Ticks> at(TimepointId i, TimepointId j) const {
    const auto d = cells_[index(i, j)];
    return d == kUnbounded ? std::nullopt : std::optional<Ticks>(d);
  }
  /// Stores a finite distance; throws stn::Error when it is too large to tell from "unbounded".
  void set(TimepointId i, TimepointId j, Ticks d);
  /// Bytes an n x n matrix takes.
  [[nodiscard]] static std::uint64_t bytes_for(std::uint64_t n) { return n * n * sizeof(Ticks); }
  /// How a cell stores "unbounded"; at() turns it into nothing. Finite distances never reach it.
  static constexpr Ticks kUnbounded = INT64_MAX;

 private:
  friend DistanceMatrix apsp_floyd_warshall(const DistanceGraph& graph, unsigned threads);
  [[nodiscard]] std::size_t index(TimepointId i, TimepointId j) const {
    return std::size_t{i} * n_ + j;
  }

  std::uint32_t n_;
  std::vector<Ticks> cells_;
};

enum class ApspAlgorithm { automatic, johnson, floyd_warshall };

/// Johnson's algorithm: Dijkstra from every source over weights reduced by `potential`
/// (from check_consistency), sources spread over `threads` threads (0: all cores).
[[nodiscard]] DistanceMatrix apsp_johnson(const DistanceGraph& graph,
                                          const std::vector<Ticks>& potential,
                                          unsigned threads = 0);

/// Floyd-Warshall, blocked for the cache, rounds spread over `threads` threads (0: all cores),
/// unchecked vector arithmetic where no sum can overflow. REQUIRES: no negative cycle.
[[nodiscard]] DistanceMatrix apsp_floyd_warshall(const DistanceGraph& graph, unsigned threads = 0);

/// Johnson for sparse graphs, Floyd-Warshall for dense ones.
[[nodiscard]] ApspAlgorithm choose_apsp_algorithm(const DistanceGraph& graph);

/// The matrix by `algorithm` (automatic: choose_apsp_algorithm).
[[nodiscard]] DistanceMatrix apsp(const DistanceGraph& graph, const std::vector<Ticks>& potential,
                                  ApspAlgorithm algorithm, unsigned threads = 0);

}  // namespace stn
