#include "stn/dispatcher.hpp"

#include <algorithm>
#include <numeric>

namespace stn {
inline namespace STN_TICKS {

namespace {

/// Union-find leaders of the [0, 0] pairs: simultaneous events.
std::vector<std::uint32_t> simultaneous_units(const Network& network) {
  std::vector<std::uint32_t> leader(network.timepoints.size());
  std::iota(leader.begin(), leader.end(), 0);
  const auto find = [&](std::uint32_t v) {
    while (leader[v] != v) v = leader[v] = leader[leader[v]];
    return v;
  };
  for (const auto& c : network.constraints) {
    if (c.lower == 0 && c.upper == 0) leader[find(c.from)] = find(c.to);
  }
  for (auto& l : leader) l = find(l);
  return leader;
}

}  // namespace

Dispatcher::Dispatcher(const Network& network, const std::vector<Window>& windows)
    : network_(network),
      out_(network.timepoints.size()),
      in_(network.timepoints.size()),
      unit_of_(network.timepoints.size()),
      lower_(network.timepoints.size()),
      upper_(network.timepoints.size()),
      time_(network.timepoints.size()),
      lower_cause_(network.timepoints.size()),
      upper_cause_(network.timepoints.size()) {
  for (std::uint32_t i = 0; i < network.constraints.size(); ++i) {
    const auto& c = network.constraints[i];
    if (c.upper)
      out_[c.from].push_back({c.to, *c.upper, i}), in_[c.to].push_back({c.from, *c.upper, i});
    if (c.lower)
      out_[c.to].push_back({c.from, negate(*c.lower), i}),
          in_[c.from].push_back({c.to, negate(*c.lower), i});
  }
  const auto leader = simultaneous_units(network);
  std::vector<std::uint32_t> index(leader.size(), UINT32_MAX);
  for (TimepointId v = 0; v < leader.size(); ++v) {
    if (index[leader[v]] == UINT32_MAX)
      index[leader[v]] = static_cast<std::uint32_t>(units_.size()), units_.emplace_back();
    unit_of_[v] = index[leader[v]];
    units_[unit_of_[v]].push_back(v);
  }
  for (TimepointId v = 0; v < windows.size(); ++v)
    lower_[v] = windows[v].earliest, upper_[v] = windows[v].latest;
}

/// The enabling rule: `member` waits for every event it must follow over a negative edge,
/// outside its own unit, until that event has run.
const Dispatcher::Edge* Dispatcher::awaited(TimepointId member) const {
  const auto it = std::find_if(out_[member].begin(), out_[member].end(), [&](const Edge& e) {
    return e.weight < 0 && !executed(e.other) && unit_of_[e.other] != unit_of_[member];
  });
  return it == out_[member].end() ? nullptr : &*it;
}

std::vector<TimepointId> Dispatcher::enabled() const {
  std::vector<TimepointId> result;
  for (const auto& members : units_) {
    if (executed(members.front())) continue;
    if (std::none_of(members.begin(), members.end(),
                     [&](TimepointId m) { return awaited(m) != nullptr; })) {
      result.push_back(members.front());
    }
  }
  return result;
}

Window Dispatcher::window(TimepointId v) const {
  Window w;
  for (const auto m : unit(v)) {
    if (lower_[m] && (!w.earliest || *lower_[m] > *w.earliest)) w.earliest = lower_[m];
    if (upper_[m] && (!w.latest || *upper_[m] < *w.latest)) w.latest = upper_[m];
  }
  return w;
}

std::optional<Ticks> Dispatcher::deadline() const {
  std::optional<Ticks> earliest;
  for (TimepointId v = 0; v < upper_.size(); ++v) {
    if (!executed(v) && upper_[v] && (!earliest || *upper_[v] < *earliest)) earliest = upper_[v];
  }
  return earliest;
}

std::optional<Refusal> Dispatcher::execute(TimepointId v, Ticks t) {
  if (executed(v)) return Refusal{"it has already run, at " + network_.decimal_text(*time_[v]), {}};
  if (now_ && t < *now_)
    return Refusal{"time runs forward: it is already " + network_.decimal_text(*now_), {}};
  for (const auto m : unit(v)) {
    if (const auto* e = awaited(m)) {
      return Refusal{"it is not enabled: " + network_.timepoints.name(e->other) + " must run first",
                     {e->constraint}};
    }
    const auto because = [](const std::optional<BoundCause>& cause) {
      return cause ? std::vector<std::uint32_t>{cause->constraint} : std::vector<std::uint32_t>{};
    };
    const auto source = [](const std::optional<BoundCause>& cause) {
      return cause ? std::string() : std::string(" (its window relative to the origin)");
    };
    if (lower_[m] && t < *lower_[m]) {
      return Refusal{"too early: " + network_.timepoints.name(m) + " may not run before " +
                         network_.decimal_text(*lower_[m]) + source(lower_cause_[m]),
                     because(lower_cause_[m])};
    }
    if (upper_[m] && t > *upper_[m]) {
      return Refusal{"too late: " + network_.timepoints.name(m) + " had to run by " +
                         network_.decimal_text(*upper_[m]) + source(upper_cause_[m]),
                     because(upper_cause_[m])};
    }
  }
  for (const auto m : unit(v)) propagate(m, t);
  now_ = t;
  return std::nullopt;
}

void Dispatcher::propagate(TimepointId v, Ticks t) {
  time_[v] = t;
  ++executed_count_;
  for (const auto& e : out_[v]) {  // t(other) <= t + weight
    const auto bound = add(t, e.weight);
    if (!upper_[e.other] || bound < *upper_[e.other])
      upper_[e.other] = bound, upper_cause_[e.other] = BoundCause{v, e.constraint};
  }
  for (const auto& e : in_[v]) {  // t - t(other) <= weight: t(other) >= t - weight
    const auto bound = add(t, negate(e.weight));
    if (!lower_[e.other] || bound > *lower_[e.other])
      lower_[e.other] = bound, lower_cause_[e.other] = BoundCause{v, e.constraint};
  }
}

}  // namespace STN_TICKS
}  // namespace stn
