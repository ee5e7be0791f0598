#include "stn/dijkstra.hpp"

#include <algorithm>

namespace stn {

namespace {
/// Signed distances as unsigned keys of the same order.
std::uint64_t as_key(Ticks d) {
  return static_cast<std::uint64_t>(d) ^ (std::uint64_t{1} << 63);
}
}  // namespace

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

Dijkstra::Dijkstra(std::uint32_t n) : nodes_(n) {
  settled_.reserve(n);
}

void Dijkstra::run(const DistanceGraph& graph, const std::vector<Ticks>& reduced,
                   TimepointId source) {
  run(graph, reduced, {{source, 0}});
}

void Dijkstra::run(const DistanceGraph& graph, const std::vector<Ticks>& reduced,
                   const std::vector<std::pair<TimepointId, Ticks>>& sources) {
  ++run_;
  settled_.clear();
  if (queued_ > 0) {  // a run left by an exception (an overflow)
    for (auto& bucket : buckets_) bucket.clear();
    queued_ = 0;
  }
  last_ = UINT64_MAX;
  for (const auto& [source, distance] : sources) last_ = std::min(last_, as_key(distance));
  for (const auto& [source, distance] : sources) improve(source, distance);
  while (queued_ > 0) {
    const auto entry = pop();
    const auto u = entry.node;
    auto& node = nodes_[u];
    if (node.settled == run_ || as_key(node.distance) != entry.key) continue;  // stale
    node.settled = run_;
    settled_.push_back(u);
    const auto du = node.distance;
    for (auto a = graph.begin[u]; a < graph.begin[u + 1]; ++a)
      improve(graph.arcs[a].head, add(du, reduced[a]));
  }
}

void Dijkstra::improve(TimepointId v, Ticks d) {
  auto& node = nodes_[v];
  if (node.stamp != run_) {
    node = {d, run_, 0};
  } else if (node.settled == run_ || d >= node.distance) {
    return;
  } else {
    node.distance = d;
  }
  push({as_key(d), v});
}

void Dijkstra::push(Entry entry) {
  buckets_[bucket_of(entry.key)].push_back(entry);
  ++queued_;
}

Dijkstra::Entry Dijkstra::pop() {
  if (buckets_[0].empty()) {
    // Take the least key of the first non-empty bucket as the new reference, and spread that
    // bucket out below it: every entry moves to a lower bucket.
    std::size_t i = 1;
    while (buckets_[i].empty()) ++i;
    auto& spread = buckets_[i];
    last_ = UINT64_MAX;
    for (const auto& entry : spread) last_ = std::min(last_, entry.key);
    for (const auto& entry : spread) buckets_[bucket_of(entry.key)].push_back(entry);
    spread.clear();
  }
  const auto entry = buckets_[0].back();
  buckets_[0].pop_back();
  --queued_;
  return entry;
}

}  // namespace stn
