#pragma once
/// Dijkstra's algorithm over non-negative (reduced) arc weights, with scratch space reused
/// from run to run so that one source costs O(what it reaches), not O(n).

#include <vector>

#include "stn/distance_graph.hpp"

namespace stn {

/// Johnson's reweighting: weight + potential[tail] - potential[head] >= 0 for every arc, by
/// arc index. REQUIRES: `potential` feasible (from check_consistency).
[[nodiscard]] std::vector<Ticks> reduced_weights(const DistanceGraph& graph,
                                                 const std::vector<Ticks>& potential);

class Dijkstra {
 public:
  explicit Dijkstra(std::uint32_t n);

  /// Shortest reduced distances from `source`. REQUIRES: reduced[a] >= 0 for every arc a.
  void run(const DistanceGraph& graph, const std::vector<Ticks>& reduced, TimepointId source);
  /// From several sources at once, each starting at its own distance.
  void run(const DistanceGraph& graph, const std::vector<Ticks>& reduced,
           const std::vector<std::pair<TimepointId, Ticks>>& sources);

  /// The reached timepoints in the order they were settled (non-decreasing distance).
  [[nodiscard]] const std::vector<TimepointId>& settled() const { return settled_; }
  [[nodiscard]] bool reached(TimepointId v) const { return nodes_[v].stamp == run_; }
  /// REQUIRES: reached(v).
  [[nodiscard]] Ticks distance(TimepointId v) const { return nodes_[v].distance; }

 private:
  /// All that a relaxation touches, in one 16-byte record.
  struct Node {
    Ticks distance = 0;
    std::uint32_t stamp = 0;  // run_ when distance is from this run
    std::uint32_t settled = 0;
  };
  /// A radix heap (Ahuja, Mehlhorn, Orlin & Tarjan 1990): Dijkstra's keys never go below the
  /// last one taken, so an entry sits in the bucket of the highest bit where it differs from
  /// that key. Pushing is appending; an improved node is pushed again and its stale entry
  /// skipped when it comes out.
  struct Entry {
    std::uint64_t key;  // the distance with its sign bit flipped: unsigned order = signed order
    TimepointId node;
  };
  void improve(TimepointId v, Ticks d);
  void push(Entry entry);
  Entry pop();
  [[nodiscard]] std::size_t bucket_of(std::uint64_t key) const {
    return key == last_ ? 0 : 64 - static_cast<std::size_t>(__builtin_clzll(key ^ last_));
  }

  std::vector<Node> nodes_;
  std::vector<Entry> buckets_[65];
  std::size_t queued_ = 0;
  std::uint64_t last_ = 0;  // the key taken last
  std::vector<TimepointId> settled_;
  std::uint32_t run_ = 0;
};

}  // namespace stn
