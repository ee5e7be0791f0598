#include "stn/dijkstra.hpp"

#include <algorithm>

#include "stn/huge_pages.hpp"

namespace stn {
inline namespace STN_TICKS {

std::vector<Ticks> reduced_weights(const DistanceGraph& graph,
                                   const std::vector<Ticks>& potential) {
  std::vector<Ticks> reduced;
  reserve_huge(reduced, graph.arcs.size());
  reduced.resize(graph.arcs.size());
  for (TimepointId u = 0; u < graph.size(); ++u) {
    for (auto a = graph.begin[u]; a < graph.begin[u + 1]; ++a) {
      const auto& arc = graph.arcs[a];
      reduced[a] = add(add(arc.weight, potential[u]), negate(potential[arc.head]));
    }
  }
  return reduced;
}

Dijkstra::Dijkstra(std::uint32_t n) : distance_(n, kUnreached) {
  settled_.reserve(n);
}

void Dijkstra::run(const DistanceGraph& graph, const std::vector<Ticks>& reduced,
                   TimepointId source, std::optional<TimepointId> until) {
  run(graph, reduced, {{source, 0}}, until);
}

void Dijkstra::run(const DistanceGraph& graph, const std::vector<Ticks>& reduced,
                   const std::vector<std::pair<TimepointId, Ticks>>& sources,
                   std::optional<TimepointId> until) {
  // What the last run reached was settled, unless an overflow or `until` cut it short.
  for (const auto v : settled_) distance_[v] = kUnreached;
  settled_.clear();
  if (queued_ > 0) {
    for (auto& bucket : buckets_) bucket.clear();
    queued_ = 0;
    std::fill(distance_.begin(), distance_.end(), kUnreached);
  }
  last_ = ~UnsignedTicks{0};
  for (const auto& [source, distance] : sources) last_ = std::min(last_, as_key(distance));
  for (const auto& [source, distance] : sources) improve(source, distance);
  while (queued_ > 0) {
    const auto entry = pop();
    const auto u = entry.node;
    if (as_key(distance_[u]) != entry.key) continue;  // stale: improved since
    settled_.push_back(u);
    if (u == until) return;  // what is still queued is reset by the next run
    const auto du = distance_[u];
    for (auto a = graph.begin[u]; a < graph.begin[u + 1]; ++a)
      improve(graph.arcs[a].head, add(du, reduced[a]));
  }
}

Dijkstra::Entry Dijkstra::pop() {
  if (buckets_[0].empty()) {
    // Take the least key of the first non-empty bucket as the new reference, and spread that
    // bucket out below it: every entry moves to a lower bucket.
    std::size_t i = 1;
    while (buckets_[i].empty()) ++i;
    auto& spread = buckets_[i];
    last_ = ~UnsignedTicks{0};
    for (const auto& entry : spread) last_ = std::min(last_, entry.key);
    for (const auto& entry : spread) buckets_[bucket_of(entry.key)].push_back(entry);
    spread.clear();
  }
  const auto entry = buckets_[0].back();
  buckets_[0].pop_back();
  --queued_;
  return entry;
}

}  // namespace STN_TICKS
}  // namespace stn
