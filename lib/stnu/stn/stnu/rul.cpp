/// Dynamic controllability after RUL- (Cairo, Hunsberger & Rizzi 2018): one backward propagation
/// per contingent link instead of one per negative node.
///
/// The LO-graph holds the requirements and the lower-case edges (A -> C, weight l); a potential
/// for it makes every weight non-negative to Dijkstra. A link (A, x, y, C) is bypassed by a
/// Dijkstra back from C: a node X at LO-distance D(X) from C gets the wait X -> A labelled C of
/// weight D(X) - y by the upper-case rule. Where D(X) >= y - x the label goes (label removal) and
/// the wait is an ordinary edge, inserted into the LO-graph, unless a way from X over ordinary
/// edges to another such node, then its edge, is lighter (the edge would add nothing); nodes
/// nearer than that keep the label, so the search goes on behind them, through lower-case edges of
/// other links (the cross case), never through the link's own. Expanding the activation of a link
/// not yet bypassed needs that link's edges first: the search goes on around it, collecting
/// every such link (as RUL2021 does), and when it ends they are bypassed and the search run
/// again (not resumed). A search that comes to a link in progress closes a semi-reducible
/// negative cycle, as does a negative loop at A or a negative cycle in the LO-graph with the
/// bypass edges. Otherwise the network is dynamically controllable.

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "stn/algorithms/monotone_queue.hpp"
#include "stn/base/progress.hpp"
#include "stn/stnu/controllability.hpp"
#include "stn/stnu/dc_checkers.hpp"

namespace stn {
inline namespace STN_TICKS {

// Named, so that a unity build can hold this file beside the other checker (both have an Edge).
namespace rul {
namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

/// A moat edge A -> Y stands for a link's own lower case followed by its moat, a path C ~> Y
/// whose weight goes negative only at Y (the lower-case rule): the one way the search of a
/// link may use its own lower case, through a loop from C back to C. It is kept for that
/// link's search only, in edges_ but in neither in_ nor out_.
enum class EdgeKind : std::uint8_t { ordinary, lower_case, bypass, moat };

/// `t(to) - t(from) <= weight`. origin: the ArcSource of an ordinary edge, the link of a
/// lower-case one, the bypass record of a bypass edge, the moat record of a moat edge.
struct Edge {
  TimepointId from;
  TimepointId to;
  Ticks weight;
  std::uint32_t origin;
  EdgeKind kind;
};

/// A bypass edge X -> A of link `link`: the path X ~> C of that link's last search, then its
/// upper case.
struct Bypass {
  std::uint32_t link;
  TimepointId from;
};

struct Moat {
  std::uint32_t link;
  std::vector<std::uint32_t> path;  // C ~> Y, edge ids in path order
};

enum class Status : std::uint8_t { unstarted, in_progress, done };

class Rul {
 public:
  /// `waits`: keep what each search expanded, for derivation() (a check needs none of it).
  Rul(const Network& network, const DistanceGraph& graph, std::vector<ContingentLink> links,
      bool waits);
  std::optional<std::vector<CycleStep>> run();
  /// After run() found no cycle: what the searches derived.
  RulDerivation derivation() &&;

 private:
  /// What a search ended with: done, an interruption by a link, or a cycle (steps_ holds it).
  struct Outcome {
    enum { done, interrupted, cycle } what;
    std::uint32_t link = kNone;
  };
  bool check_lo_graph();
  /// The potential after link's bypass edges went in, all of them into its activation A: a
  /// Dijkstra from A over reduced weights lowers what A reaches; reaching the tail X of a
  /// bypass edge low enough closes a negative cycle A ~> X -> A (put in steps_: false).
  bool lower_potential(std::uint32_t link, std::size_t first_bypass);
  bool bypass_all(std::uint32_t first);
  Outcome search(std::uint32_t link);
  /// Leaves out of `bypass` (a search's tails in the order settled) every tail X' with a path
  /// X' ~> X over the LO-graph's edges (no lower case) through tails, to a tail X whose edge
  /// makes it lighter than X' -> A: X' ~> X -> A is in the graph, so X' -> A adds nothing.
  /// A Dijkstra over the tails alone, from each at its key.
  void drop_dominated(std::vector<std::pair<TimepointId, Ticks>>& bypass);
  /// The moat edges of link's own lower case, by Dijkstra forward from C, each node with a
  /// negative distance a moat's end: (Y, moat edge id); only those that can close a loop
  /// lighter than y - x, where they make the negative loop at A.
  std::vector<std::pair<TimepointId, std::uint32_t>> moats(std::uint32_t link);
  /// A new search from `source` at key `key`, in heap_ (one search at a time).
  void start_search(TimepointId source, Ticks key);
  /// The next node the search settles, with its key, skipping stale entries; or nothing.
  std::optional<std::pair<Ticks, TimepointId>> settle_next();
  /// Offers `w` the key `candidate` by edge `e` (in the class: most offers are refused at once).
  void offer(TimepointId w, Ticks candidate, std::uint32_t e) {
    auto& mark = mark_[w];
    if (mark.stamp == run_ && (mark.settled || candidate >= mark.reduced)) return;
    mark = {candidate, run_, e, false};
    heap_.push(candidate, w);
  }
  /// The edge's weight under the potential: >= 0 for every edge of the LO-graph.
  [[nodiscard]] Ticks reduced_weight(const Edge& edge) const {
    return add(add(edge.weight, potential_[edge.from]), negate(potential_[edge.to]));
  }
  void add_edge(const Edge& edge);
  /// The reduced weight kept in edge e's entry of in_, after the potential of an end changed.
  void refresh_in(std::uint32_t e) {
    in_[edges_[e].to][in_at_[e]].reduced = reduced_weight(edges_[e]);
  }
  /// The edges of link's last search tree from `from` back to its contingent end.
  /// (Sorts the tree the first time: only a certificate needs one.)
  std::vector<std::uint32_t> tree_path(std::uint32_t link, TimepointId from);
  /// What a certificate step expands: an edge, or a link's upper case.
  struct Item {
    bool upper_case;
    std::uint32_t id;  // the link, or the edge
  };
  void expand(std::vector<Item> items);
  void append_edge(std::uint32_t edge);
  void close_at(std::uint32_t link, TimepointId from);  // from ~> C(link), then its upper case

  std::vector<ContingentLink> links_;
  bool waits_;
  std::vector<Edge> edges_;
  /// An edge of the LO-graph as the backward searches read it, with its reduced weight under
  /// the potential (kept up to date as the potential moves, which is rare beside the
  /// relaxations: an entry is all a relaxation reads of its edge).
  struct InEdge {
    Ticks reduced;
    TimepointId from;
    std::uint32_t edge;
  };
  std::vector<std::vector<InEdge>> in_;                // the LO-graph's edges by head
  std::vector<std::uint32_t> in_at_;                   // by edge: its place in in_[head]
  std::vector<std::vector<std::uint32_t>> out_;        // edge ids by tail (the LO-graph's)
  std::vector<std::uint32_t> lower_edge_;              // by link: its lower-case edge
  std::vector<std::vector<std::uint32_t>> activated_;  // links by activation
  std::vector<Ticks> potential_;
  std::vector<Status> status_;
  std::vector<Bypass> bypasses_;
  std::vector<Moat> moats_;
  /// Each link's last search tree: (node, edge toward C), in the order settled until a
  /// certificate looks into it, then sorted by node (tree_sorted_).
  std::vector<std::vector<std::pair<TimepointId, std::uint32_t>>> trees_;
  std::vector<bool> tree_sorted_;
  /// Each link's last search: the executable nodes it expanded, with their distance to C.
  std::vector<std::vector<std::pair<TimepointId, Ticks>>> expanded_;
  std::vector<bool> contingent_;  // by timepoint: some link's contingent end
  /// Links in progress, each needing the next one in progress above it, and between them the
  /// links, not yet started, that one of them needs too (a link may stand twice: only its
  /// highest place is in the chain).
  std::vector<std::uint32_t> stack_;
  /// The unfinished links whose activations the last interrupted search reached.
  std::vector<std::uint32_t> waiting_;
  // Scratch of one search, one record per node (a relaxation touches one cache line), reset
  // by stamp.
  struct Mark {
    Ticks reduced;
    std::uint32_t stamp = 0;
    std::uint32_t parent;
    bool settled;
  };
  std::vector<Mark> mark_;
  /// The tails of the bypass edges a search found, by node (stamped with its run): the
  /// reduced length of the lightest way to A known (below the tail's own key in mark_ when it
  /// goes through other tails).
  struct Tail {
    std::uint32_t stamp = 0;
    Ticks key = 0;
  };
  std::vector<Tail> tail_;
  /// The searches' queue: monotone, as the keys are reduced distances over reduced weights.
  RadixHeap heap_;
  std::uint32_t run_ = 0;
  std::vector<CycleStep> steps_;
  ProgressStage* progress_ = nullptr;  // links bypassed, shown on standard error when asked
};

Rul::Rul(const Network& network, const DistanceGraph& graph, std::vector<ContingentLink> links,
         bool waits)
    : links_(std::move(links)),
      waits_(waits),
      in_(graph.size()),
      out_(graph.size()),
      activated_(graph.size()),
      status_(links_.size(), Status::unstarted),
      trees_(links_.size()),
      tree_sorted_(links_.size(), false),
      expanded_(links_.size()),
      contingent_(graph.size(), false),
      mark_(graph.size()),
      tail_(graph.size()) {
  for (TimepointId u = 0; u < graph.size(); ++u) {
    for (const auto& arc : graph.out(u)) {
      if (!network.is_contingent(arc.source.constraint()))
        add_edge({u, arc.head, arc.weight, arc.source.packed, EdgeKind::ordinary});
    }
  }
  for (std::uint32_t k = 0; k < links_.size(); ++k) {
    lower_edge_.push_back(static_cast<std::uint32_t>(edges_.size()));
    add_edge(
        {links_[k].activation, links_[k].contingent, links_[k].lower, k, EdgeKind::lower_case});
    activated_[links_[k].activation].push_back(k);
    contingent_[links_[k].contingent] = true;
  }
}

void Rul::add_edge(const Edge& edge) {
  const auto e = static_cast<std::uint32_t>(edges_.size());
  in_at_.resize(e + 1);
  in_at_[e] = static_cast<std::uint32_t>(in_[edge.to].size());
  // Before the first potential (the input's edges), weight 0 until check_lo_graph has one.
  in_[edge.to].push_back({potential_.empty() ? Ticks{0} : reduced_weight(edge), edge.from, e});
  out_[edge.from].push_back(e);
  edges_.push_back(edge);
}

std::optional<std::vector<CycleStep>> Rul::run() {
  if (!check_lo_graph()) return steps_;
  ProgressStage progress("deciding dynamic controllability", links_.size(), "contingent links");
  progress_ = &progress;
  // Latest contingent end first (under the potential, a schedule): a search goes back from C
  // over precedences to later timepoints, whose links are then done, and is seldom
  // interrupted (on the hard family, 6 interruptions for 250 links instead of 240).
  std::vector<std::uint32_t> order(links_.size());
  std::iota(order.begin(), order.end(), 0U);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return potential_[links_[a].contingent] > potential_[links_[b].contingent];
  });
  for (const auto k : order) {
    if (status_[k] == Status::unstarted && !bypass_all(k)) return steps_;
  }
  return std::nullopt;
}

/// The potential of the LO-graph (requirements and lower cases); on a negative cycle, puts it
/// in steps_ and returns false.
bool Rul::check_lo_graph() {
  const auto n = static_cast<std::uint32_t>(in_.size());
  const auto graph = group_by_tail(n, [&](auto visit) {
    for (std::uint32_t e = 0; e < edges_.size(); ++e)
      visit(edges_[e].from, Arc{edges_[e].to, ArcSource{e}, edges_[e].weight});
  });
  auto consistency = check_consistency(graph);
  if (consistency.consistent()) {
    potential_ = std::move(consistency.potential);
    for (std::uint32_t e = 0; e < edges_.size(); ++e) refresh_in(e);
    return true;
  }
  for (const auto& arc : consistency.cycle->arcs) append_edge(arc.source.packed);
  return false;
}

/// Bypasses `first` and every link its searches need first, depth first.
bool Rul::bypass_all(std::uint32_t first) {
  stack_ = {first};
  while (!stack_.empty()) {
    const auto link = stack_.back();
    if (status_[link] == Status::done) {  // a lower place of a link bypassed above it
      stack_.pop_back();
      continue;
    }
    status_[link] = Status::in_progress;
    const auto first_bypass = edges_.size();
    const auto outcome = search(link);
    if (outcome.what == Outcome::cycle) return false;
    if (outcome.what == Outcome::interrupted) {
      if (outcome.link != kNone) {  // it reached a link in progress: the chain is a cycle
        // A(other) ~> C(top) -UC-> A(top) ~> C(below) -UC-> ... ~> C(other) -UC-> A(other).
        std::vector<bool> closed(links_.size(), false);
        auto level = stack_.size();
        auto from = links_[outcome.link].activation;
        for (;;) {
          const auto at = stack_[--level];
          if (status_[at] != Status::in_progress || closed[at]) continue;
          closed[at] = true;
          close_at(at, from);
          if (at == outcome.link) break;
          from = links_[at].activation;
        }
        return false;
      }
      // Every link it waits for, bypassed first (the first reached on top), then it again.
      stack_.insert(stack_.end(), waiting_.rbegin(), waiting_.rend());
      continue;
    }
    stack_.pop_back();
    status_[link] = Status::done;
    progress_->advance();
    if (!lower_potential(link, first_bypass)) return false;
  }
  return true;
}

void Rul::start_search(TimepointId source, Ticks key) {
  ++run_;
  mark_[source] = {key, run_, kNone, false};
  heap_.reset(key);
  heap_.push(key, source);
}

std::optional<std::pair<Ticks, TimepointId>> Rul::settle_next() {
  while (!heap_.empty()) {
    const auto entry = heap_.top();
    heap_.pop();
    const auto key = RadixHeap::distance_of(entry.key);
    auto& mark = mark_[entry.node];
    if (mark.settled || key != mark.reduced) continue;
    mark.settled = true;
    return std::pair{key, entry.node};
  }
  return std::nullopt;
}

bool Rul::lower_potential(std::uint32_t link, std::size_t first_bypass) {
  const auto a = links_[link].activation;
  Ticks lowest = 0;  // how far the potential of A goes down
  for (auto e = first_bypass; e < edges_.size(); ++e) {
    if (edges_[e].kind == EdgeKind::bypass)
      lowest = std::min(
          lowest, add(add(potential_[edges_[e].from], edges_[e].weight), negate(potential_[a])));
  }
  if (lowest == 0) return true;
  start_search(a, lowest);
  std::vector<std::pair<TimepointId, Ticks>> lowered;
  while (const auto next = settle_next()) {
    const auto [key, u] = *next;
    lowered.emplace_back(u, key);
    for (const auto e : out_[u]) {
      const auto& edge = edges_[e];
      const auto candidate = add(key, reduced_weight(edge));
      if (edge.to == a && candidate < lowest) {  // A ~> u -> A: a negative cycle
        std::vector<std::uint32_t> path{e};
        for (auto at = u; at != a; at = edges_[mark_[at].parent].from)
          path.push_back(mark_[at].parent);
        for (auto i = path.size(); i-- > 0;) append_edge(path[i]);
        return false;
      }
      if (candidate < 0) offer(edge.to, candidate, e);
    }
  }
  for (const auto& [v, by] : lowered) potential_[v] = add(potential_[v], by);
  for (const auto& [v, by] : lowered) {
    for (const auto& in : in_[v]) refresh_in(in.edge);
    for (const auto e : out_[v]) refresh_in(e);
  }
  return true;
}

std::vector<std::pair<TimepointId, std::uint32_t>> Rul::moats(std::uint32_t link) {
  const auto& l = links_[link];
  const auto threshold = add(l.upper, negate(l.lower));
  start_search(l.contingent, 0);
  std::vector<std::pair<TimepointId, std::uint32_t>> found;
  while (const auto next = settle_next()) {
    const auto [key, y] = *next;
    // A loop C ~> Y ~> C weighs at least Y's reduced distance (the potential bounds the way
    // back), and a moat edge only matters in a loop lighter than y - x: none from here on.
    if (key >= threshold) break;
    const auto distance = add(add(key, negate(potential_[l.contingent])), potential_[y]);
    if (distance < 0) {  // a moat ends here: A -> Y by the lower-case rule
      Moat moat{link, {}};
      for (auto at = y; at != l.contingent; at = edges_[mark_[at].parent].from)
        moat.path.push_back(mark_[at].parent);
      std::reverse(moat.path.begin(), moat.path.end());
      moats_.push_back(std::move(moat));
      found.emplace_back(y, static_cast<std::uint32_t>(edges_.size()));
      edges_.push_back({l.activation, y, add(l.lower, distance),
                        static_cast<std::uint32_t>(moats_.size() - 1), EdgeKind::moat});
      continue;
    }
    for (const auto e : out_[y]) offer(edges_[e].to, add(key, reduced_weight(edges_[e])), e);
  }
  std::sort(found.begin(), found.end());
  return found;
}

Rul::Outcome Rul::search(std::uint32_t link) {
  const auto& l = links_[link];
  const auto threshold = add(l.upper, negate(l.lower));  // D(X) >= y - x: the label goes
  const auto moat_edges = threshold > 0 ? moats(link) : decltype(moats(link)){};
  start_search(l.contingent, 0);
  std::vector<std::pair<TimepointId, std::uint32_t>> tree;
  std::vector<std::pair<TimepointId, Ticks>> bypass;
  std::vector<std::pair<TimepointId, Ticks>> expanded;
  const auto finish = [&](Outcome outcome) {
    trees_[link] = std::move(tree);
    tree_sorted_[link] = false;
    expanded_[link] = std::move(expanded);
    return outcome;
  };
  const auto own_lower_case = lower_edge_[link];
  waiting_.clear();
  while (const auto next = settle_next()) {
    const auto [key, x] = *next;
    tree.emplace_back(x, mark_[x].parent);
    // D(X): the path's weight from the reduced one.
    const auto distance = add(add(key, negate(potential_[x])), potential_[l.contingent]);
    if (x == l.activation) {
      if (distance < l.upper) {  // a negative loop at A: A ~> C, then C may take y
        const auto outcome = finish({Outcome::cycle});
        close_at(link, x);
        return outcome;
      }
      continue;
    }
    if (distance >= threshold) {  // C itself when x = y: the upper case is an ordinary edge
      bypass.emplace_back(x, add(distance, negate(l.upper)));
      continue;
    }
    // An activation of a link not yet bypassed is not expanded: the search goes on around it,
    // collecting every such link, so that all are bypassed before the search runs again
    // (RUL2021 collects them too). A link in progress closes a cycle at once.
    bool blocked = false;
    for (const auto other : activated_[x]) {
      if (other == link || status_[other] == Status::done) continue;
      if (status_[other] == Status::in_progress) return finish({Outcome::interrupted, other});
      waiting_.push_back(other);
      blocked = true;
    }
    if (blocked) continue;
    if (waits_ && !contingent_[x]) expanded.emplace_back(x, distance);
    for (const auto& in : in_[x]) {
      if (in.edge != own_lower_case) offer(in.from, add(key, in.reduced), in.edge);
    }
    const auto moat = std::lower_bound(moat_edges.begin(), moat_edges.end(), std::pair{x, 0U});
    if (moat != moat_edges.end() && moat->first == x) {
      const auto& edge = edges_[moat->second];
      offer(edge.from, add(key, reduced_weight(edge)), moat->second);
    }
  }
  if (!waiting_.empty()) return finish({Outcome::interrupted});
  drop_dominated(bypass);
  for (const auto& [from, weight] : bypass) {
    bypasses_.push_back({link, from});
    add_edge({from, l.activation, weight, static_cast<std::uint32_t>(bypasses_.size() - 1),
              EdgeKind::bypass});
  }
  return finish({Outcome::done});
}

void Rul::drop_dominated(std::vector<std::pair<TimepointId, Ticks>>& bypass) {
  if (bypass.size() < 2) return;
  for (const auto& [x, weight] : bypass) tail_[x] = {run_, mark_[x].reduced};
  heap_.reset(mark_[bypass.front().first].reduced);  // the first settled: the least key
  for (const auto& [x, weight] : bypass) heap_.push(mark_[x].reduced, x);
  while (!heap_.empty()) {
    const auto entry = heap_.top();
    heap_.pop();
    const auto key = RadixHeap::distance_of(entry.key);
    if (key != tail_[entry.node].key) continue;  // stale
    // Only a contingent end has a lower-case edge coming in: elsewhere no look at the edge
    // itself (on the hard family at N = 10,000 a tenth of the check went to that look).
    const bool contingent = contingent_[entry.node];
    for (const auto& in : in_[entry.node]) {
      auto& tail = tail_[in.from];
      if (tail.stamp != run_) continue;
      if (contingent && edges_[in.edge].kind == EdgeKind::lower_case) continue;
      // Strictly lighter: every dominated tail's way ends at a tail that keeps its edge.
      if (const auto candidate = add(key, in.reduced); candidate < tail.key) {
        tail.key = candidate;
        heap_.push(candidate, in.from);
      }
    }
  }
  std::erase_if(
      bypass, [&](const auto& tail) { return tail_[tail.first].key < mark_[tail.first].reduced; });
}

RulDerivation Rul::derivation() && {
  RulDerivation derived;
  derived.potential = std::move(potential_);
  for (const auto& edge : edges_) {
    if (edge.kind == EdgeKind::bypass) derived.bypass.push_back({edge.from, edge.to, edge.weight});
  }
  for (std::uint32_t k = 0; k < links_.size(); ++k) {
    for (const auto& [x, distance] : expanded_[k])
      derived.waits.push_back({x, links_[k].contingent, add(links_[k].upper, negate(distance))});
  }
  return derived;
}

std::vector<std::uint32_t> Rul::tree_path(std::uint32_t link, TimepointId from) {
  std::vector<std::uint32_t> path;
  auto& tree = trees_[link];
  if (!tree_sorted_[link]) {
    std::sort(tree.begin(), tree.end());
    tree_sorted_[link] = true;
  }
  for (auto x = from; x != links_[link].contingent;) {
    const auto it = std::lower_bound(tree.begin(), tree.end(), std::pair{x, 0U});
    path.push_back(it->second);
    x = edges_[it->second].to;
  }
  return path;
}

void Rul::close_at(std::uint32_t link, TimepointId from) {
  std::vector<Item> items;
  for (const auto e : tree_path(link, from)) items.push_back({false, e});
  items.push_back({true, link});
  expand(std::move(items));
}

void Rul::append_edge(std::uint32_t edge) {
  expand({{false, edge}});
}

/// The items in input terms, without recursion: a bypass edge as the path it stands for and
/// its upper case, a moat edge as its lower case and its moat.
void Rul::expand(std::vector<Item> items) {
  std::vector<Item> stack(items.rbegin(), items.rend());
  const auto push = [&](const std::vector<Item>& more) {
    stack.insert(stack.end(), more.rbegin(), more.rend());
  };
  while (!stack.empty()) {
    const auto item = stack.back();
    stack.pop_back();
    if (steps_.size() == kMaxCertificateSteps) throw_certificate_too_long();
    if (item.upper_case) {
      const auto& l = links_[item.id];
      steps_.push_back(
          {l.contingent, l.activation, negate(l.upper), StepKind::upper_case, l.constraint});
      continue;
    }
    const auto& e = edges_[item.id];
    if (e.kind == EdgeKind::bypass) {
      const auto& b = bypasses_[e.origin];
      std::vector<Item> path;
      for (const auto step : tree_path(b.link, b.from)) path.push_back({false, step});
      path.push_back({true, b.link});
      push(path);
      continue;
    }
    if (e.kind == EdgeKind::moat || e.kind == EdgeKind::lower_case) {
      const auto& l = links_[e.kind == EdgeKind::moat ? moats_[e.origin].link : e.origin];
      steps_.push_back({l.activation, l.contingent, l.lower, StepKind::lower_case, l.constraint});
      if (e.kind == EdgeKind::moat) {
        std::vector<Item> path;
        for (const auto step : moats_[e.origin].path) path.push_back({false, step});
        push(path);
      }
      continue;
    }
    const ArcSource source{e.origin};
    steps_.push_back(
        {e.from, e.to, e.weight, StepKind::bound, source.constraint(), source.is_lower()});
  }
}

}  // namespace
}  // namespace rul

std::optional<std::vector<CycleStep>> rul_cycle(const Network& network, const DistanceGraph& graph,
                                                std::vector<ContingentLink> links) {
  return rul::Rul(network, graph, std::move(links), false).run();
}

RulDerivation rul_derivation(const Network& network, const DistanceGraph& graph,
                             std::vector<ContingentLink> links) {
  rul::Rul rul(network, graph, std::move(links), true);
  if (rul.run()) throw std::logic_error("rul_derivation: the network is not controllable");
  return std::move(rul).derivation();
}

}  // namespace STN_TICKS
}  // namespace stn
