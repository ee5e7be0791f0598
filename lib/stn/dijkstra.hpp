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
    std::uint32_t stamp = 0;     // run_ when distance is from this run
    std::uint32_t position = 0;  // index in heap_, or kSettled
  };
  /// A heap entry carries its key, so that sifting compares adjacent memory.
  struct Entry {
    Ticks key;
    TimepointId node;
  };
  void push_or_decrease(TimepointId v, Ticks d);
  TimepointId pop();
  void sift_up(std::uint32_t i, Entry entry);
  void sift_down(std::uint32_t i, Entry entry);
  void place(std::uint32_t i, Entry entry) {
    heap_[i] = entry;
    nodes_[entry.node].position = i;
  }

  std::vector<Node> nodes_;
  std::vector<Entry> heap_;  // a 4-ary heap: shallower than binary, children adjacent
  std::vector<TimepointId> settled_;
  std::uint32_t run_ = 0;
};

}  // namespace stn
