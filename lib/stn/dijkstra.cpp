#include "stn/dijkstra.hpp"

namespace stn {

namespace {
constexpr std::uint32_t kSettled = UINT32_MAX;
}

std::vector<Ticks> reduced_weights(const DistanceGraph& graph, const std::vector<Ticks>& potential) {
  std::vector<Ticks> reduced(graph.arcs.size());
  for (TimepointId u = 0; u < graph.size(); ++u) {
    for (auto a = graph.begin[u]; a < graph.begin[u + 1]; ++a) {
      const auto& arc = graph.arcs[a];
      reduced[a] = add(add(arc.weight, potential[u]), negate(potential[arc.head]));
    }
  }
  return reduced;
}

Dijkstra::Dijkstra(std::uint32_t n) : distance_(n), stamp_(n, 0), position_(n, kSettled) {
  heap_.reserve(n);
  settled_.reserve(n);
}

void Dijkstra::run(const DistanceGraph& graph, const std::vector<Ticks>& reduced, TimepointId source) {
  run(graph, reduced, {{source, 0}});
}

void Dijkstra::run(const DistanceGraph& graph, const std::vector<Ticks>& reduced,
                   const std::vector<std::pair<TimepointId, Ticks>>& sources) {
  ++run_;
  settled_.clear();
  for (const auto& [source, distance] : sources) push_or_decrease(source, distance);
  while (!heap_.empty()) {
    const auto u = pop();
    settled_.push_back(u);
    const auto du = distance_[u];
    for (auto a = graph.begin[u]; a < graph.begin[u + 1]; ++a) {
      const auto v = graph.arcs[a].head;
      if (stamp_[v] == run_ && position_[v] == kSettled) continue;
      push_or_decrease(v, add(du, reduced[a]));
    }
  }
}

void Dijkstra::push_or_decrease(TimepointId v, Ticks d) {
  if (stamp_[v] != run_) {
    stamp_[v] = run_;
    distance_[v] = d;
    position_[v] = static_cast<std::uint32_t>(heap_.size());
    heap_.push_back(v);
    sift_up(position_[v]);
  } else if (d < distance_[v]) {
    distance_[v] = d;
    sift_up(position_[v]);
  }
}

TimepointId Dijkstra::pop() {
  const auto top = heap_.front();
  position_[top] = kSettled;
  const auto last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) {
    heap_[0] = last;
    position_[last] = 0;
    sift_down(0);
  }
  return top;
}

void Dijkstra::sift_up(std::uint32_t i) {
  const auto v = heap_[i];
  while (i > 0) {
    const auto parent = (i - 1) / 2;
    if (distance_[heap_[parent]] <= distance_[v]) break;
    heap_[i] = heap_[parent];
    position_[heap_[i]] = i;
    i = parent;
  }
  heap_[i] = v;
  position_[v] = i;
}

void Dijkstra::sift_down(std::uint32_t i) {
  const auto v = heap_[i];
  const auto size = static_cast<std::uint32_t>(heap_.size());
  for (;;) {
    auto child = 2 * i + 1;
    if (child >= size) break;
    if (child + 1 < size && distance_[heap_[child + 1]] < distance_[heap_[child]]) ++child;
    if (distance_[heap_[child]] >= distance_[v]) break;
    heap_[i] = heap_[child];
    position_[heap_[i]] = i;
    i = child;
  }
  heap_[i] = v;
  position_[v] = i;
}

}  // namespace stn
