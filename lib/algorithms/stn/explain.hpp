#pragma once
/// Why a bound holds and what to relax when nothing works: shortest paths with the arcs that
/// make them, and the least change to one bound of a conflict that restores consistency.

#include <optional>
#include <vector>

#include "stn/consistency.hpp"
#include "stn/dijkstra.hpp"
#include "stn/tick_width.hpp"

namespace stn {
inline namespace STN_TICKS {

/// A chain of arcs from one timepoint to another whose weights sum to `bound`: together the
/// constraints they come from imply t(last) - t(first) <= bound.
struct Chain {
  Ticks bound = 0;
  std::vector<CycleArc> arcs;  ///< in path order; empty for a timepoint to itself
};

/// Shortest chains in a consistent network, by Dijkstra over Johnson-reweighted arcs: each
/// costs one single-source search and a walk back along tight arcs.
class ChainFinder {
 public:
  /// REQUIRES: `potential` feasible for `graph` (check_consistency's).
  ChainFinder(const DistanceGraph& graph, std::vector<Ticks> potential);

  /// The tightest bound on t(to) - t(from) with its chain, or nothing when unbounded.
  [[nodiscard]] std::optional<Chain> shortest(TimepointId from, TimepointId to);

 private:
  const DistanceGraph& graph_;
  DistanceGraph into_;  // the same arcs grouped by head
  std::vector<Ticks> potential_;
  std::vector<Ticks> reduced_;
  Dijkstra search_;                  // its scratch serves every search
  std::vector<std::uint32_t> rank_;  // settling order of the last search; UINT32_MAX: not reached
};

/// The least change to one bound of a conflict that makes the network consistent: that bound's
/// arc given weight `weight` (with every other bound as it is), or nothing when other
/// conflicts remain even without that bound.
struct Repair {
  CycleArc arc;
  std::optional<Ticks> weight;
};

/// A repair for each bound on `cycle` (each once), sorted by the size of the change, those
/// that do not suffice last. Costs one consistency check and one search per bound.
[[nodiscard]] std::vector<Repair> repairs(const DistanceGraph& graph, const NegativeCycle& cycle);

/// Every minimal conflict (a simple negative cycle: no proper part of its bounds conflicts) up to
/// `limit`, `first` first, by Reiter's hitting-set tree: each node checks the network without
/// the bounds on its path and branches on the bounds of the conflict found. Complete when fewer
/// than `limit` come back and `complete` is set; at most `limit` * 16 checks.
struct Conflicts {
  std::vector<NegativeCycle> cycles;
  bool complete = false;
};
[[nodiscard]] Conflicts all_conflicts(const DistanceGraph& graph, const NegativeCycle& first,
                                      std::size_t limit);

}  // namespace STN_TICKS
}  // namespace stn
