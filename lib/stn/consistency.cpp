#include "stn/consistency.hpp"

#include <algorithm>

namespace stn {

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

/// The shortest-path tree of BFCT, threaded in preorder with depths, so the subtree of v is
/// v and the nodes after it of greater depth. The virtual source is node n, the thread's head.
class ShortestPathTree {
 public:
  explicit ShortestPathTree(std::uint32_t n)
      : next_(n + 1), prev_(n + 1), depth_(n + 1, 1), parent_(n + 1, n), parent_arc_(n + 1, kNone),
        in_tree_(n + 1, 1) {
    // The thread starts as root, 0, 1, ..., n-1: every timepoint a child of the source.
    for (std::uint32_t v = 0; v < n; ++v) link(v == 0 ? n : v - 1, v);
    link(n == 0 ? n : n - 1, n);
    depth_[n] = 0;
  }

  [[nodiscard]] bool in_tree(TimepointId v) const { return in_tree_[v] != 0; }
  [[nodiscard]] TimepointId parent(TimepointId v) const { return parent_[v]; }
  [[nodiscard]] std::uint32_t parent_arc(TimepointId v) const { return parent_arc_[v]; }

  /// Removes the subtree of v from the tree; returns true when `u` was in it (a cycle).
  bool disassemble(TimepointId v, TimepointId u) {
    if (!in_tree(v)) return false;
    bool found = v == u;
    const auto top = depth_[v];
    auto x = next_[v];
    in_tree_[v] = 0;
    while (depth_[x] > top) {
      found = found || x == u;
      in_tree_[x] = 0;
      x = next_[x];
    }
    link(prev_[v], x);
    return found;
  }

  /// Hangs leaf v under u by arc `arc`.
  void attach(TimepointId v, TimepointId u, std::uint32_t arc) {
    parent_[v] = u;
    parent_arc_[v] = arc;
    depth_[v] = depth_[u] + 1;
    in_tree_[v] = 1;
    link(v, next_[u]);
    link(u, v);
  }

 private:
  void link(std::uint32_t a, std::uint32_t b) {
    next_[a] = b;
    prev_[b] = a;
  }

  std::vector<std::uint32_t> next_, prev_, depth_, parent_, parent_arc_;
  std::vector<char> in_tree_;
};

/// A FIFO of distinct nodes in a ring of n slots.
class NodeQueue {
 public:
  explicit NodeQueue(std::uint32_t n) : ring_(std::max<std::uint32_t>(n, 1)), queued_(n, 0) {}
  void push(TimepointId v) {
    if (queued_[v] != 0) return;
    queued_[v] = 1;
    ring_[tail_] = v;
    tail_ = tail_ + 1 == ring_.size() ? 0 : tail_ + 1;
    ++size_;
  }
  TimepointId pop() {
    const auto v = ring_[head_];
    head_ = head_ + 1 == ring_.size() ? 0 : head_ + 1;
    --size_;
    queued_[v] = 0;
    return v;
  }
  [[nodiscard]] bool empty() const { return size_ == 0; }

 private:
  std::vector<TimepointId> ring_;
  std::vector<char> queued_;
  std::size_t head_ = 0, tail_ = 0, size_ = 0;
};

/// The cycle closed by arc `closing` (u -> v): the tree path from v down to u, then the arc.
NegativeCycle cycle_through(const DistanceGraph& graph, const ShortestPathTree& tree, TimepointId u,
                            std::uint32_t closing) {
  NegativeCycle cycle;
  const auto arc_of = [&](TimepointId tail, std::uint32_t index) {
    const auto& arc = graph.arcs[index];
    return CycleArc{tail, arc.head, arc.weight, arc.source};
  };
  const auto v = graph.arcs[closing].head;
  for (auto x = u; x != v; x = tree.parent(x)) cycle.arcs.push_back(arc_of(tree.parent(x), tree.parent_arc(x)));
  std::reverse(cycle.arcs.begin(), cycle.arcs.end());
  cycle.arcs.push_back(arc_of(u, closing));
  for (const auto& arc : cycle.arcs) cycle.sum = add(cycle.sum, arc.weight);
  return cycle;
}

}  // namespace

Consistency check_consistency(const DistanceGraph& graph) {
  const auto n = graph.size();
  std::vector<Ticks> distance(n, 0);
  ShortestPathTree tree(n);
  NodeQueue queue(n);
  for (TimepointId v = 0; v < n; ++v) queue.push(v);
  while (!queue.empty()) {
    const auto u = queue.pop();
    if (!tree.in_tree(u)) continue;  // its distance is stale: an ancestor improved since
    for (auto a = graph.begin[u]; a < graph.begin[u + 1]; ++a) {
      const auto& arc = graph.arcs[a];
      const auto candidate = add(distance[u], arc.weight);
      if (candidate >= distance[arc.head]) continue;
      distance[arc.head] = candidate;
      if (tree.disassemble(arc.head, u)) return {{}, cycle_through(graph, tree, u, a)};
      tree.attach(arc.head, u, a);
      queue.push(arc.head);
    }
  }
  return {std::move(distance), std::nullopt};
}

std::vector<Ticks> schedule_from_potentials(const std::vector<Ticks>& potential,
                                            std::optional<TimepointId> origin) {
  if (potential.empty()) return {};
  const auto zero = origin ? potential[*origin] : *std::min_element(potential.begin(), potential.end());
  std::vector<Ticks> times(potential.size());
  for (std::size_t v = 0; v < potential.size(); ++v) times[v] = add(potential[v], negate(zero));
  return times;
}

}  // namespace stn
