#include "stn/explain.hpp"

#include <algorithm>

#include "stn/dijkstra.hpp"
#include "stn/error.hpp"

namespace stn {

ChainFinder::ChainFinder(const DistanceGraph& graph, std::vector<Ticks> potential)
    : graph_(graph),
      into_(reversed(graph)),
      potential_(std::move(potential)),
      reduced_(reduced_weights(graph, potential_)) {}

std::optional<Chain> ChainFinder::shortest(TimepointId from, TimepointId to) {
  Dijkstra search(graph_.size());
  search.run(graph_, reduced_, from);
  if (!search.reached(to)) return std::nullopt;
  // Walk back from `to` along tight arcs, each from a timepoint settled earlier: Dijkstra's
  // own tree has such an arc into every reached timepoint, so the walk ends at `from`.
  std::vector<std::uint32_t> rank(graph_.size(), UINT32_MAX);
  const auto& settled = search.settled();
  for (std::uint32_t k = 0; k < settled.size(); ++k) rank[settled[k]] = k;
  Chain chain;
  for (auto v = to; v != from;) {
    const Arc* parent = nullptr;
    for (const auto& arc : into_.out(v)) {
      const auto u = arc.head;  // the arc's tail
      if (rank[u] >= rank[v]) continue;
      const auto reduced = arc.weight + potential_[u] - potential_[v];
      if (search.distance(u) + reduced == search.distance(v)) {
        parent = &arc;
        break;
      }
    }
    if (parent == nullptr) throw Error("internal: no tight arc into a reached timepoint");
    chain.arcs.push_back({parent->head, v, parent->weight, parent->source});
    v = parent->head;
  }
  std::reverse(chain.arcs.begin(), chain.arcs.end());
  chain.bound = search.distance(to) - potential_[from] + potential_[to];
  return chain;
}

std::vector<Repair> repairs(const DistanceGraph& graph, const NegativeCycle& cycle) {
  std::vector<Repair> found;
  for (const auto& arc : cycle.arcs) {
    const auto same = [&](const Repair& r) { return r.arc.source.packed == arc.source.packed; };
    if (std::any_of(found.begin(), found.end(), same)) continue;
    // The graph without this bound: consistent, or the bound alone does not suffice.
    const auto without = group_by_tail(graph.size(), graph.arcs.size() - 1, [&](auto visit) {
      for (TimepointId v = 0; v < graph.size(); ++v) {
        for (const auto& a : graph.out(v)) {
          if (a.source.packed != arc.source.packed) visit(v, a);
        }
      }
    });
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

}  // namespace stn
