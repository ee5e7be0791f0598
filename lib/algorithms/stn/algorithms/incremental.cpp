#include "stn/algorithms/incremental.hpp"

#include <limits>
#include <stdexcept>
#include <utility>

#include "stn/base/error.hpp"
#include "stn/model/pair_naming.hpp"

namespace stn {
inline namespace STN_TICKS {

IncrementalNetwork::IncrementalNetwork(Network network, std::vector<Ticks> potential)
    : network_(std::move(network)), potential_(std::move(potential)) {
  if (potential_.size() != network_.timepoints.size())
    throw std::logic_error("IncrementalNetwork: one potential per timepoint");
  const auto m = network_.constraints.size();
  network_.annotations.resize(m);
  network_.source.reset();  // slots are renumbered by use: the file's places would mislead
  network_.dispatchable = false;
  alive_.assign(m, true);
  live_ = m;
  out_.resize(potential_.size());
  in_.resize(potential_.size());
  out_at_.resize(2 * m);
  in_at_.resize(2 * m);
  for (std::uint32_t slot = 0; slot < m; ++slot) {
    const auto& c = network_.constraints[slot];
    for (const auto source : {ArcSource::upper_of(slot), ArcSource::lower_of(slot)}) {
      if (source.is_lower() ? c.lower : c.upper) link(source.packed), ++arcs_;
    }
    const auto& id = network_.annotations[slot].id;
    if (!id.empty()) ids_.emplace(id, slot);  // the first of equal ids answers to it
  }
  grow_scratch();
  reach_extremes();
}

Network IncrementalNetwork::snapshot() const {
  auto copy = with_header_of(network_);
  copy.constraints.reserve(live_);
  bool annotated = false;
  for (std::uint32_t slot = 0; slot < alive_.size(); ++slot) {
    if (!alive_[slot]) continue;
    copy.constraints.push_back(network_.constraints[slot]);
    const auto& a = network_.annotations[slot];
    annotated = annotated || !a.id.empty() || !a.label.empty() || !a.meta.empty() || a.contingent;
  }
  if (annotated) {
    copy.annotations.reserve(live_);
    for (std::uint32_t slot = 0; slot < alive_.size(); ++slot) {
      if (alive_[slot]) copy.annotations.push_back(network_.annotations[slot]);
    }
  }
  return copy;
}

TimepointId IncrementalNetwork::timepoint(std::string_view name) {
  const auto before = network_.timepoints.size();
  const auto id = network_.timepoints.intern(name);
  if (network_.timepoints.size() == before) return id;
  potential_.push_back(0);  // an isolated timepoint: any time will do
  reverse_.push_back(0);
  middle_.push_back(0);
  out_.emplace_back();
  in_.emplace_back();
  grow_scratch();
  trail_.emplace_back(Undo::Kind::timepoint, id);
  settle();
  return id;
}

std::optional<std::uint32_t> IncrementalNetwork::find(std::string_view id) const {
  const auto at = ids_.find(id);
  if (at == ids_.end()) return std::nullopt;
  return at->second;
}

std::uint32_t IncrementalNetwork::take_slot() {
  if (!free_.empty()) {
    const auto slot = free_.back();
    free_.pop_back();
    return slot;
  }
  const auto slot = static_cast<std::uint32_t>(network_.constraints.size());
  if (slot >= kMaxConstraints) throw Error("too many constraints");
  network_.constraints.emplace_back();
  network_.annotations.emplace_back();
  alive_.push_back(false);
  out_at_.resize(2 * std::size_t{slot} + 2);
  in_at_.resize(2 * std::size_t{slot} + 2);
  return slot;
}

std::optional<NegativeCycle> IncrementalNetwork::add(const Constraint& constraint,
                                                     Annotation annotation) {
  ++counters_.adds;
  const auto mark = trail_.size();
  const auto slot = take_slot();
  network_.constraints[slot] = constraint;
  if (!annotation.id.empty()) ids_.emplace(annotation.id, slot);
  network_.annotations[slot] = std::move(annotation);
  alive_[slot] = true;
  ++live_;
  trail_.emplace_back(Undo::Kind::added, slot);
  return link_or_undo(slot, mark);
}

std::optional<NegativeCycle> IncrementalNetwork::link_or_undo(std::uint32_t slot,
                                                              std::size_t mark) {
  try {
    if (auto conflict = link_bounds(slot)) {
      ++counters_.conflicts;
      undo_to(mark);
      return conflict;
    }
  } catch (...) {
    undo_to(mark);
    throw;
  }
  settle();
  return std::nullopt;
}

void IncrementalNetwork::remove(std::uint32_t slot) {
  if (slot >= alive_.size() || !alive_[slot]) throw std::logic_error("remove: no such constraint");
  unlink_bounds(slot);
  alive_[slot] = false;
  --live_;
  forget_id(slot);
  trail_.emplace_back(Undo::Kind::removed, slot);
  // Without a mark no pop will bring it back: its slot is free for the next constraint.
  if (marks_.empty()) free_.push_back(slot);
  settle();
}

std::optional<NegativeCycle> IncrementalNetwork::set_bounds(std::uint32_t slot, Bound lower,
                                                            Bound upper) {
  if (slot >= alive_.size() || !alive_[slot]) throw std::logic_error("set_bounds: no such slot");
  const auto mark = trail_.size();
  auto& c = network_.constraints[slot];
  unlink_bounds(slot);
  trail_.emplace_back(Undo::Kind::bounds, slot, 0, c.lower, c.upper);
  c.lower = lower;
  c.upper = upper;
  return link_or_undo(slot, mark);
}

std::optional<std::string> IncrementalNetwork::raise_decimals(int places) {
  if (places <= network_.decimals) return std::nullopt;
  const int k = places - network_.decimals;
  // Everything that holds ticks is scaled into copies first: all or nothing.
  auto scaled = [k](Ticks t) { return checked_scale(t, k); };
  std::vector<Ticks> potential(potential_.size()), reverse(reverse_.size());
  for (std::size_t v = 0; v < potential.size(); ++v) {
    const auto p = scaled(potential_[v]), q = scaled(reverse_[v]);
    if (!p || !q || *q == std::numeric_limits<Ticks>::min())
      return "with " + std::to_string(places) + " decimal places, the times no longer fit in " +
             kTicksName + " ticks";
    potential[v] = *p;
    reverse[v] = *q;
  }
  auto trail = trail_;
  for (auto& undo : trail) {
    const auto old = scaled(undo.old);
    const auto lower = undo.lower ? scaled(*undo.lower) : std::optional<Ticks>(0);
    const auto upper = undo.upper ? scaled(*undo.upper) : std::optional<Ticks>(0);
    if (!old || !lower || !upper)
      return "with " + std::to_string(places) +
             " decimal places, an earlier bound no longer fits in " + kTicksName + " ticks";
    undo.old = *old;
    if (undo.lower) undo.lower = *lower;
    if (undo.upper) undo.upper = *upper;
  }
  if (const auto failed = network_.rescale(places)) {
    return "with " + std::to_string(places) + " decimal places, a bound of constraint " +
           network_.describe(*failed) + " no longer fits in " + kTicksName + " ticks";
  }
  potential_ = std::move(potential);
  reverse_ = std::move(reverse);
  for (TimepointId v = 0; v < potential_.size(); ++v) update_middle(v);
  trail_ = std::move(trail);
  for (TimepointId v = 0; v < out_.size(); ++v) {
    for (auto& e : out_[v]) e.weight = arc_of(e.arc).weight;
    for (auto& e : in_[v]) e.weight = arc_of(e.arc).weight;
  }
  return std::nullopt;
}

void IncrementalNetwork::push() {
  marks_.push_back(trail_.size());
}

bool IncrementalNetwork::pop() {
  if (marks_.empty()) return false;
  undo_to(marks_.back());
  marks_.pop_back();
  settle();
  return true;
}

void IncrementalNetwork::merge() {
  if (marks_.empty()) throw std::logic_error("merge without a mark");
  marks_.pop_back();
  settle();
}

void IncrementalNetwork::settle() {
  if (marks_.empty()) trail_.clear();
}

void IncrementalNetwork::undo_to(std::size_t size) {
  while (trail_.size() > size) {
    const auto undo = trail_.back();
    trail_.pop_back();
    switch (undo.kind) {
      case Undo::Kind::potential:
        potential_[undo.index] = undo.old;
        update_middle(undo.index);
        break;
      case Undo::Kind::reverse_potential:
        reverse_[undo.index] = undo.old;
        update_middle(undo.index);
        break;
      case Undo::Kind::linked:
        (void)unlink(undo.index);
        --arcs_;
        break;
      case Undo::Kind::unlinked:
        relink(undo.index, undo.out_at, undo.in_at);
        ++arcs_;
        break;
      case Undo::Kind::added: {
        alive_[undo.index] = false;
        --live_;
        forget_id(undo.index);  // its constraint and annotation stay readable until reused
        free_.push_back(undo.index);
        break;
      }
      case Undo::Kind::removed: {
        alive_[undo.index] = true;
        ++live_;
        const auto& id = network_.annotations[undo.index].id;
        if (!id.empty()) ids_.emplace(id, undo.index);
        break;
      }
      case Undo::Kind::bounds:
        network_.constraints[undo.index].lower = undo.lower;
        network_.constraints[undo.index].upper = undo.upper;
        break;
      case Undo::Kind::timepoint:
        network_.timepoints.pop_back();
        potential_.pop_back();
        reverse_.pop_back();
        middle_.pop_back();
        out_.pop_back();
        in_.pop_back();
        break;
    }
  }
}

CycleArc IncrementalNetwork::arc_of(std::uint32_t arc) const {
  const ArcSource source{arc};
  const auto& c = network_.constraints[source.constraint()];
  if (source.is_lower()) return {c.to, c.from, negate(*c.lower), source};
  return {c.from, c.to, *c.upper, source};
}

void IncrementalNetwork::link(std::uint32_t arc) {
  const auto a = arc_of(arc);
  out_at_[arc] = static_cast<std::uint32_t>(out_[a.from].size());
  out_[a.from].push_back({a.to, arc, a.weight});
  in_at_[arc] = static_cast<std::uint32_t>(in_[a.to].size());
  in_[a.to].push_back({a.from, arc, a.weight});
}

std::pair<std::uint32_t, std::uint32_t> IncrementalNetwork::unlink(std::uint32_t arc) {
  const auto a = arc_of(arc);
  auto take = [arc](std::vector<Edge>& list, std::vector<std::uint32_t>& at) {
    const auto k = at[arc];
    if (k + 1 != list.size()) {
      list[k] = list.back();
      at[list[k].arc] = k;
    }
    list.pop_back();
    return k;
  };
  const auto out = take(out_[a.from], out_at_);
  return {out, take(in_[a.to], in_at_)};
}

void IncrementalNetwork::relink(std::uint32_t arc, std::uint32_t out_at, std::uint32_t in_at) {
  const auto a = arc_of(arc);
  auto put = [arc](std::vector<Edge>& list, std::vector<std::uint32_t>& at, std::uint32_t k,
                   Edge edge) {
    at[arc] = k;
    if (k == list.size()) {
      list.push_back(edge);
      return;
    }
    list.push_back(list[k]);
    at[list.back().arc] = static_cast<std::uint32_t>(list.size() - 1);
    list[k] = edge;
  };
  put(out_[a.from], out_at_, out_at, {a.to, arc, a.weight});
  put(in_[a.to], in_at_, in_at, {a.from, arc, a.weight});
}

std::optional<NegativeCycle> IncrementalNetwork::link_bounds(std::uint32_t slot) {
  const auto& c = network_.constraints[slot];
  // [5, 3] conflicts with itself: say so rather than find a cycle through others.
  if (c.lower && c.upper && *c.lower > *c.upper) {
    NegativeCycle cycle;
    cycle.arcs.push_back(arc_of(ArcSource::upper_of(slot).packed));
    cycle.arcs.push_back(arc_of(ArcSource::lower_of(slot).packed));
    cycle.sum = stn::add(cycle.arcs[0].weight, cycle.arcs[1].weight);
    return cycle;
  }
  for (const auto source : {ArcSource::upper_of(slot), ArcSource::lower_of(slot)}) {
    if (!(source.is_lower() ? c.lower : c.upper)) continue;
    const auto arc = arc_of(source.packed);
    if (auto conflict = satisfy(arc, kForward)) return conflict;
    // The network with the arc is consistent now, so that the reversed one is too.
    if (auto conflict = satisfy(arc, kBackward)) return conflict;
    link(source.packed);
    ++arcs_;
    trail_.emplace_back(Undo::Kind::linked, source.packed);
  }
  return std::nullopt;
}

void IncrementalNetwork::unlink_bounds(std::uint32_t slot) {
  const auto& c = network_.constraints[slot];
  // In the reverse order of link_bounds, so that relinking restores the lists exactly.
  for (const auto source : {ArcSource::lower_of(slot), ArcSource::upper_of(slot)}) {
    if (!(source.is_lower() ? c.lower : c.upper)) continue;
    const auto [out_at, in_at] = unlink(source.packed);
    --arcs_;
    auto& undo = trail_.emplace_back(Undo::Kind::unlinked, source.packed);
    undo.out_at = out_at;
    undo.in_at = in_at;
  }
}

void IncrementalNetwork::forget_id(std::uint32_t slot) {
  const auto& id = network_.annotations[slot].id;
  if (const auto at = ids_.find(id); !id.empty() && at != ids_.end() && at->second == slot)
    ids_.erase(at);
}

}  // namespace STN_TICKS
}  // namespace stn
