#pragma once
/// Dijkstra's algorithm over non-negative (reduced) arc weights, with scratch space reused
/// from run to run so that one source costs O(what it reaches), not O(n).

#include <vector>

#include "stn/distance_graph.hpp"

namespace stn {

/// Johnson's reweighting: weight + potential[tail] - potential[head] >= 0 for every arc, by
/// arc index. REQUIRES: `potential` feasible (from check_consistency).
[[nodiscard]] std::vector<Ticks> reduced_weights(const DistanceGraph& graph, const std::vector<Ticks>& potential);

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
  [[nodiscard]] bool reached(TimepointId v) const { return stamp_[v] == run_; }
  /// REQUIRES: reached(v).
  [[nodiscard]] Ticks distance(TimepointId v) const { return distance_[v]; }

 private:
  void push_or_decrease(TimepointId v, Ticks d);
  TimepointId pop();
  void sift_up(std::uint32_t i);
  void sift_down(std::uint32_t i);

  std::vector<Ticks> distance_;
  std::vector<std::uint32_t> stamp_;     // run_ when distance_ is from this run
  std::vector<std::uint32_t> position_;  // index in heap_, or kSettled
  std::vector<TimepointId> heap_;
  std::vector<TimepointId> settled_;
  std::uint32_t run_ = 0;
};

}  // namespace stn
