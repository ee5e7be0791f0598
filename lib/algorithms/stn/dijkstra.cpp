#include "stn/dijkstra.hpp"

#include <algorithm>

namespace stn {
inline namespace STN_TICKS {

std::vector<Ticks> reduced_weights(const DistanceGraph& graph,
                                   const std::vector<Ticks>& potential) {
  std::vector<Ticks> reduced;
  reduced.reserve(graph.arcs.size());
  reduced.resize(graph.arcs.size());
  for (TimepointId u = 0; u < graph.size(); ++u) {
    for (auto a = graph.begin[u]; a < graph.begin[u + 1]; ++a) {
      const auto& arc = graph.arcs[a];
      reduced[a] = add(add(arc.weight, potential[u]), negate(potential[arc.head]));
    }
  }
  return reduced;
}

Dijkstra::Dijkstra(std::uint32_t n) {
  distance_.assign(n, kUnreached);
  settled_.reserve(n);
}

void Dijkstra::run(const DistanceGraph& graph, const std::vector<Ticks>& reduced,
                   TimepointId source) {
  run(graph, reduced, {{source, 0}});
}

void Dijkstra::run(const DistanceGraph& graph, const std::vector<Ticks>& reduced,
                   const std::vector<std::pair<TimepointId, Ticks>>& sources) {
  start(sources);
  while (const auto u = settle_next()) {
    const auto du = distance_[*u];
    for (auto a = graph.begin[*u]; a < graph.begin[*u + 1]; ++a)
      improve(graph.arcs[a].head, add(du, reduced[a]));
  }
}

void Dijkstra::start_from(TimepointId source) {
  if (parent_arc_.empty()) parent_arc_.assign(distance_.size(), std::uint32_t{0});
  source_ = source;
  start({{source, 0}});
}

std::optional<TimepointId> Dijkstra::step(const DistanceGraph& graph,
                                          const std::vector<Ticks>& potential) {
  const auto u = settle_next();
  if (!u) return u;
  const auto du = add(distance_[*u], potential[*u]);
  for (auto a = graph.begin[*u]; a < graph.begin[*u + 1]; ++a) {
    const auto& arc = graph.arcs[a];
    if (improve(arc.head, add(add(du, arc.weight), negate(potential[arc.head]))))
      parent_arc_[arc.head] = a;
  }
  return u;
}

std::optional<Ticks> Dijkstra::least_queued() {
  while (queued_ > 0) {
    if (buckets_[0].empty()) spread();
    const auto& entry = buckets_[0].back();
    if (as_key(distance_[entry.node]) == entry.key) return distance_[entry.node];
    buckets_[0].pop_back();  // stale: improved since
    --queued_;
  }
  return std::nullopt;
}

std::vector<std::uint32_t> Dijkstra::path(const DistanceGraph& graph, TimepointId to) const {
  // Each tree arc's tail was settled before its head, so the walk back ends at the source.
  std::vector<std::uint32_t> arcs;
  for (auto v = to; v != source_;) {
    const auto a = parent_arc_[v];
    arcs.push_back(a);
    v = tail_of(graph, a);
  }
  std::reverse(arcs.begin(), arcs.end());
  return arcs;
}

void Dijkstra::start(const std::vector<std::pair<TimepointId, Ticks>>& sources) {
  // What the last run reached was settled, unless an overflow or a stop cut it short.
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
}

std::optional<TimepointId> Dijkstra::settle_next() {
  while (queued_ > 0) {
    const auto entry = pop();
    if (as_key(distance_[entry.node]) != entry.key) continue;  // stale: improved since
    settled_.push_back(entry.node);
    return entry.node;
  }
  return std::nullopt;
}

void Dijkstra::spread() {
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

Dijkstra::Entry Dijkstra::pop() {
  if (buckets_[0].empty()) spread();
  const auto entry = buckets_[0].back();
  buckets_[0].pop_back();
  --queued_;
  return entry;
}

}  // namespace STN_TICKS
}  // namespace stn
