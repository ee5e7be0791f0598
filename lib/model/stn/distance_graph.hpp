#pragma once
/// The distance graph of an STN in compact arrays (CSR): `u` as arc from->to, `-l` as to->from.

#include <cstdint>
#include <span>
#include <vector>

#include "stn/network.hpp"
#include "stn/tick_width.hpp"

namespace stn {
inline namespace STN_TICKS {

/// Which bound of which input constraint an arc comes from, packed as constraint * 2 + bound.
struct ArcSource {
  std::uint32_t packed = 0;
  [[nodiscard]] std::uint32_t constraint() const { return packed >> 1; }
  [[nodiscard]] bool is_lower() const { return (packed & 1) != 0; }
  static ArcSource upper_of(std::uint32_t c) { return {c * 2}; }
  static ArcSource lower_of(std::uint32_t c) { return {c * 2 + 1}; }
};

/// `t(head) - t(tail) <= weight`, stored under its tail (or under its head when reversed).
struct Arc {
  TimepointId head = 0;
  ArcSource source;
  Ticks weight = 0;
};

/// Arcs grouped by tail: the arcs leaving v are arcs[begin[v] .. begin[v+1]).
struct DistanceGraph {
  std::vector<std::uint32_t> begin;  ///< size n + 1
  std::vector<Arc> arcs;

  [[nodiscard]] std::uint32_t size() const { return static_cast<std::uint32_t>(begin.size() - 1); }
  [[nodiscard]] std::span<const Arc> out(TimepointId v) const {
    return {arcs.data() + begin[v], arcs.data() + begin[v + 1]};
  }
};

/// The tail of arc `index` of `graph`, by binary search in begin. REQUIRES: index < arcs.size().
[[nodiscard]] TimepointId tail_of(const DistanceGraph& graph, std::uint32_t index);

/// The maximum number of constraints: every arc index must fit in 32 bits.
inline constexpr std::size_t kMaxConstraints = (std::size_t{1} << 31) - 1;

/// A graph of n timepoints with no arcs yet (begin all 0), in storage for big arrays.
[[nodiscard]] DistanceGraph empty_graph(std::uint32_t n);
/// Turns the arc counts in begin[v + 1] into offsets, makes room for `arc_count` arcs, and
/// returns where each tail's next arc goes.
[[nodiscard]] std::vector<std::uint32_t> place_arcs(DistanceGraph& graph, std::size_t arc_count);

/// CSR by counting sort: `emit(visit)` must call visit(tail, arc) for every arc, the same way
/// each time; it is called twice (count, then place).
template <typename Emit>
[[nodiscard]] DistanceGraph group_by_tail(std::uint32_t n, std::size_t arc_count, Emit emit) {
  auto graph = empty_graph(n);
  emit([&](TimepointId tail, const Arc&) { ++graph.begin[tail + 1]; });
  auto next = place_arcs(graph, arc_count);
  emit([&](TimepointId tail, const Arc& arc) { graph.arcs[next[tail]++] = arc; });
  return graph;
}

/// The distance graph of `network`. REQUIRES: every bound negatable (readers ensure it).
[[nodiscard]] DistanceGraph distance_graph(const Network& network);

/// The same arcs grouped by head: arcs[begin[v] .. begin[v+1]) enter v, `head` holds the tail.
[[nodiscard]] DistanceGraph reversed(const DistanceGraph& graph);

/// The graph with timepoint order[k] renamed k. REQUIRES: `order` a permutation of the ids.
[[nodiscard]] DistanceGraph renumbered(const DistanceGraph& graph,
                                       const std::vector<TimepointId>& order);

}  // namespace STN_TICKS
}  // namespace stn
