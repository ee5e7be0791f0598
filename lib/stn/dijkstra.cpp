#include "stn/dijkstra.hpp"

namespace stn {

namespace {
constexpr std::uint32_t kSettled = UINT32_MAX;
constexpr std::uint32_t kArity = 4;
}  // namespace

std::vector<Ticks> reduced_weights(const DistanceGraph& graph,
                                   const std::vector<Ticks>& potential) {
  std::vector<Ticks> reduced(graph.arcs.size());
  for (TimepointId u = 0; u < graph.size(); ++u) {
    for (auto a = graph.begin[u]; a < graph.begin[u + 1]; ++a) {
      const auto& arc = graph.arcs[a];
      reduced[a] = add(add(arc.weight, potential[u]), negate(potential[arc.head]));
    }
  }
  return reduced;
}

Dijkstra::Dijkstra(std::uint32_t n) : nodes_(n) {
  heap_.reserve(n);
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
  for (const auto& [source, distance] : sources) push_or_decrease(source, distance);
  while (!heap_.empty()) {
    const auto u = pop();
    settled_.push_back(u);
    const auto du = nodes_[u].distance;
    for (auto a = graph.begin[u]; a < graph.begin[u + 1]; ++a) {
      const auto v = graph.arcs[a].head;
      if (nodes_[v].stamp == run_ && nodes_[v].position == kSettled) continue;
      push_or_decrease(v, add(du, reduced[a]));
    }
  }
}

void Dijkstra::push_or_decrease(TimepointId v, Ticks d) {
  auto& node = nodes_[v];
  if (node.stamp != run_) {
    node = {d, run_, static_cast<std::uint32_t>(heap_.size())};
    heap_.push_back({d, v});
    sift_up(node.position, {d, v});
  } else if (d < node.distance) {
    node.distance = d;
    sift_up(node.position, {d, v});
  }
}

TimepointId Dijkstra::pop() {
  const auto top = heap_.front().node;
  nodes_[top].position = kSettled;
  const auto last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) sift_down(0, last);
  return top;
}

void Dijkstra::sift_up(std::uint32_t i, Entry entry) {
  while (i > 0) {
    const auto parent = (i - 1) / kArity;
    if (heap_[parent].key <= entry.key) break;
    place(i, heap_[parent]);
    i = parent;
  }
  place(i, entry);
}

void Dijkstra::sift_down(std::uint32_t i, Entry entry) {
  const auto size = static_cast<std::uint32_t>(heap_.size());
  for (;;) {
    const auto first = kArity * i + 1;
    if (first >= size) break;
    auto best = first;
    for (auto c = first + 1; c < std::min(first + kArity, size); ++c) {
      if (heap_[c].key < heap_[best].key) best = c;
    }
    if (heap_[best].key >= entry.key) break;
    place(i, heap_[best]);
    i = best;
  }
  place(i, entry);
}

}  // namespace stn
