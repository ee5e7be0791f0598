#pragma once
/// Dijkstra's algorithm over non-negative (reduced) arc weights, with scratch space reused
/// from run to run so that one source costs O(what it reaches), not O(n).

#include <optional>
#include <vector>

#include "stn/distance_graph.hpp"
#include "stn/tick_width.hpp"

namespace stn {
inline namespace STN_TICKS {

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
  /// The same search for one source, a step at a time (for a search from both ends), with
  /// each arc's reduced weight (weight + potential[tail] - potential[head]) computed as it is
  /// scanned, so that a search that stops early costs no pass over every arc first. It
  /// records the tree, for path(). start_from resets the search; each step settles the next
  /// timepoint and relaxes its arcs, and returns it, or nothing when the search is done.
  /// REQUIRES: `potential` feasible for `graph`, the same in every step of a search.
  void start_from(TimepointId source);
  std::optional<TimepointId> step(const DistanceGraph& graph, const std::vector<Ticks>& potential);
  /// The least distance still queued (no timepoint settles below it), or nothing.
  [[nodiscard]] std::optional<Ticks> least_queued();
  /// The arcs of the tree path from start_from's source to `to`, in path order, as indices
  /// into graph.arcs. REQUIRES: reached(to) in a search by step() over `graph`.
  [[nodiscard]] std::vector<std::uint32_t> path(const DistanceGraph& graph, TimepointId to) const;

  /// The reached timepoints in the order they were settled (non-decreasing distance).
  [[nodiscard]] const std::vector<TimepointId>& settled() const { return settled_; }
  [[nodiscard]] bool reached(TimepointId v) const { return distance_[v] != kUnreached; }
  /// REQUIRES: reached(v).
  [[nodiscard]] Ticks distance(TimepointId v) const { return distance_[v]; }

 private:
  /// No distance reaches kTicksMax (improve() calls that an overflow), so it marks "unreached".
  static constexpr Ticks kUnreached = kTicksMax;
  /// A radix heap (Ahuja, Mehlhorn, Orlin & Tarjan 1990): Dijkstra's keys never go below the
  /// last one taken, so an entry sits in the bucket of the highest bit where it differs from
  /// that key. Pushing is appending; an improved node is pushed again and its stale entry
  /// skipped when it comes out. Improvements are strict, so one entry of a node has its
  /// final distance as key, and it is the first of them out.
  static constexpr std::size_t kKeyBits = sizeof(UnsignedTicks) * 8;
  struct Entry {
    UnsignedTicks key;  // the distance with its sign bit flipped: unsigned order = signed order
    TimepointId node;
  };
  static UnsignedTicks as_key(Ticks d) {
    return static_cast<UnsignedTicks>(d) ^ (UnsignedTicks{1} << (kKeyBits - 1));
  }
  /// A settled node is never improved: its distance is at most every key still queued, and
  /// the weights are non-negative. True when `d` is v's distance now.
  bool improve(TimepointId v, Ticks d) {
    if (d >= distance_[v]) {
      if (d == kUnreached) [[unlikely]]
        throw_sum_overflow();
      return false;
    }
    distance_[v] = d;
    buckets_[bucket_of(as_key(d))].push_back({as_key(d), v});
    ++queued_;
    return true;
  }
  /// Clears what the last run left and queues the sources.
  void start(const std::vector<std::pair<TimepointId, Ticks>>& sources);
  /// The next timepoint to settle, or nothing when the queue is empty.
  std::optional<TimepointId> settle_next();
  /// REQUIRES: queued_ > 0 and buckets_[0] empty.
  void spread();
  Entry pop();
  [[nodiscard]] std::size_t bucket_of(UnsignedTicks key) const {
    return key == last_ ? 0 : kKeyBits - leading_zeros(key ^ last_);
  }
  /// REQUIRES: x != 0.
  static std::size_t leading_zeros(UnsignedTicks x) {
    if constexpr (kKeyBits == 64) {
      return static_cast<std::size_t>(__builtin_clzll(static_cast<std::uint64_t>(x)));
    } else {
      const auto high = static_cast<std::uint64_t>(x >> 32 >> 32);
      return high != 0
                 ? static_cast<std::size_t>(__builtin_clzll(high))
                 : 64 + static_cast<std::size_t>(__builtin_clzll(static_cast<std::uint64_t>(x)));
    }
  }

  std::vector<Ticks> distance_;  // kUnreached but for the nodes the last run reached
  std::vector<Entry> buckets_[kKeyBits + 1];
  std::size_t queued_ = 0;
  UnsignedTicks last_ = 0;  // the key taken last
  std::vector<TimepointId> settled_;
  std::vector<std::uint32_t> parent_arc_;  // step()'s tree: the arc into each reached one
  TimepointId source_ = 0;                 // start_from's
};

}  // namespace STN_TICKS
}  // namespace stn
