#include "stn/explain.hpp"

#include <algorithm>
#include <deque>
#include <set>

#include "stn/error.hpp"

namespace stn {
inline namespace STN_TICKS {

ChainFinder::ChainFinder(const DistanceGraph& graph, std::vector<Ticks> potential)
    : graph_(graph),
      into_(reversed(graph)),
      potential_(std::move(potential)),
      reduced_(reduced_weights(graph, potential_)),
      search_(graph.size()),
      rank_(graph.size(), UINT32_MAX) {}

std::optional<Chain> ChainFinder::shortest(TimepointId from, TimepointId to) {
  for (const auto v : search_.settled()) rank_[v] = UINT32_MAX;  // the last search's
  search_.run(graph_, reduced_, from, to);
  if (!search_.reached(to)) return std::nullopt;
  // Walk back from `to` along tight arcs, each from a timepoint settled earlier: Dijkstra's
  // own tree has such an arc into every reached timepoint, so the walk ends at `from`.
  const auto& settled = search_.settled();
  for (std::uint32_t k = 0; k < settled.size(); ++k) rank_[settled[k]] = k;
  Chain chain;
  for (auto v = to; v != from;) {
    const Arc* parent = nullptr;
    for (const auto& arc : into_.out(v)) {
      const auto u = arc.head;  // the arc's tail
      if (rank_[u] >= rank_[v]) continue;
      const auto reduced = arc.weight + potential_[u] - potential_[v];
      if (search_.distance(u) + reduced == search_.distance(v)) {
        parent = &arc;
        break;
      }
    }
    if (parent == nullptr) throw Error("internal: no tight arc into a reached timepoint");
    chain.arcs.push_back({parent->head, v, parent->weight, parent->source});
    v = parent->head;
  }
  std::reverse(chain.arcs.begin(), chain.arcs.end());
  chain.bound = search_.distance(to) - potential_[from] + potential_[to];
  return chain;
}

namespace {

/// `graph` without the arcs of the bounds in `removed` (sorted packed sources).
DistanceGraph without_bounds(const DistanceGraph& graph,
                             const std::vector<std::uint32_t>& removed) {
  const auto gone = [&](const Arc& a) {
    return std::binary_search(removed.begin(), removed.end(), a.source.packed);
  };
  std::size_t kept = 0;
  for (const auto& a : graph.arcs) kept += gone(a) ? 0 : 1;
  return group_by_tail(graph.size(), kept, [&](auto visit) {
    for (TimepointId v = 0; v < graph.size(); ++v) {
      for (const auto& a : graph.out(v)) {
        if (!gone(a)) visit(v, a);
      }
    }
  });
}

/// A conflict as the sorted set of its bounds.
std::vector<std::uint32_t> bounds_of(const NegativeCycle& cycle) {
  std::vector<std::uint32_t> bounds;
  for (const auto& arc : cycle.arcs) bounds.push_back(arc.source.packed);
  std::sort(bounds.begin(), bounds.end());
  bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
  return bounds;
}

}  // namespace

Conflicts all_conflicts(const DistanceGraph& graph, const NegativeCycle& first, std::size_t limit) {
  Conflicts found;
  if (limit == 0) return found;
  std::set<std::vector<std::uint32_t>> seen_conflicts{bounds_of(first)};
  std::set<std::vector<std::uint32_t>> seen_paths;
  found.cycles.push_back(first);
  std::deque<std::vector<std::uint32_t>> paths;  // breadth first: small removals first
  const auto branch = [&](const std::vector<std::uint32_t>& path, const NegativeCycle& cycle) {
    for (const auto bound : bounds_of(cycle)) {
      auto next = path;
      next.insert(std::upper_bound(next.begin(), next.end(), bound), bound);
      if (seen_paths.insert(next).second) paths.push_back(std::move(next));
    }
  };
  branch({}, first);
  std::size_t checks = 0;
  while (!paths.empty() && found.cycles.size() < limit) {
    if (++checks > limit * 16) return found;
    const auto path = std::move(paths.front());
    paths.pop_front();
    auto result = check_consistency(without_bounds(graph, path));
    if (result.consistent()) continue;
    if (seen_conflicts.insert(bounds_of(*result.cycle)).second)
      found.cycles.push_back(*result.cycle);
    branch(path, *result.cycle);
  }
  found.complete = paths.empty();
  return found;
}

std::vector<Repair> repairs(const DistanceGraph& graph, const NegativeCycle& cycle) {
  std::vector<Repair> found;
  for (const auto& arc : cycle.arcs) {
    const auto same = [&](const Repair& r) { return r.arc.source.packed == arc.source.packed; };
    if (std::any_of(found.begin(), found.end(), same)) continue;
    // The graph without this bound: consistent, or the bound alone does not suffice.
    const auto without = without_bounds(graph, {arc.source.packed});
    auto consistency = check_consistency(without);
    if (!consistency.consistent()) {
      found.push_back({arc, std::nullopt});
      continue;
    }
    // The rest of the cycle is a path back from the arc's head to its tail; the arc must be
    // at least minus the shortest such path.
    ChainFinder chains(without, std::move(consistency.potential));
    const auto back = chains.shortest(arc.to, arc.from);
    if (!back) throw Error("internal: a conflict's other arcs form no path");
    found.push_back({arc, -back->bound});
  }
  std::stable_sort(found.begin(), found.end(), [](const Repair& a, const Repair& b) {
    if (!a.weight || !b.weight) return a.weight.has_value() && !b.weight.has_value();
    return *a.weight - a.arc.weight < *b.weight - b.arc.weight;
  });
  return found;
}

}  // namespace STN_TICKS
}  // namespace stn
