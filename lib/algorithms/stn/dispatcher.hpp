#pragma once
/// The online dispatcher of Muscettola, Morris & Tsamardinos (1998) on a minimal dispatchable
/// network: an event runs only when enabled (every predecessor over a negative edge executed)
/// and active (now inside its window); each execution is propagated to its neighbours.
/// Simultaneous events (joined by [0, 0]) run together as one unit.

#include <optional>
#include <string>
#include <vector>

#include "stn/network.hpp"
#include "stn/schedule.hpp"
#include "stn/tick_width.hpp"

namespace stn {
inline namespace STN_TICKS {

/// A window bound and where it came from: the executed event and the network edge.
struct BoundCause {
  TimepointId executed = 0;
  std::uint32_t constraint = 0;  ///< in the dispatcher's network
};

/// Why an execution was refused, with the constraints it would violate.
struct Refusal {
  std::string reason;
  std::vector<std::uint32_t> constraints;  ///< in the dispatcher's network
};

class Dispatcher {
 public:
  /// REQUIRES: `network` dispatchable (stn::minimal_network output); `windows` its windows
  /// relative to the origin (stn::execution_windows), the origin's being [0, 0].
  Dispatcher(const Network& network, const std::vector<Window>& windows);

  /// Executes v's unit at time t, or says why not (state unchanged then).
  [[nodiscard]] std::optional<Refusal> execute(TimepointId v, Ticks t);

  /// Unexecuted units whose predecessors over negative edges are all executed: one member each.
  [[nodiscard]] std::vector<TimepointId> enabled() const;
  /// The unit's window now: the intersection of its members' windows.
  [[nodiscard]] Window window(TimepointId v) const;
  /// The earliest deadline among unexecuted events: time may not pass it.
  [[nodiscard]] std::optional<Ticks> deadline() const;
  /// The members of v's unit (v's simultaneous events, v included).
  [[nodiscard]] const std::vector<TimepointId>& unit(TimepointId v) const {
    return units_[unit_of_[v]];
  }

  [[nodiscard]] bool executed(TimepointId v) const { return time_[v].has_value(); }
  [[nodiscard]] std::optional<Ticks> time(TimepointId v) const { return time_[v]; }
  [[nodiscard]] std::optional<Ticks> now() const { return now_; }
  [[nodiscard]] bool finished() const { return executed_count_ == time_.size(); }
  /// The bounds of v's window, with their causes, for explanations.
  [[nodiscard]] const std::optional<BoundCause>& lower_cause(TimepointId v) const {
    return lower_cause_[v];
  }
  [[nodiscard]] const std::optional<BoundCause>& upper_cause(TimepointId v) const {
    return upper_cause_[v];
  }

 private:
  struct Edge {
    TimepointId other;
    Ticks weight;  ///< t(head) - t(tail) <= weight, for the arc stored under its tail
    std::uint32_t constraint;
  };
  [[nodiscard]] const Edge* awaited(TimepointId member) const;
  void propagate(TimepointId v, Ticks t);

  const Network& network_;
  std::vector<std::vector<Edge>> out_, in_;
  std::vector<std::uint32_t> unit_of_;
  std::vector<std::vector<TimepointId>> units_;
  std::vector<std::optional<Ticks>> lower_, upper_, time_;
  std::vector<std::optional<BoundCause>> lower_cause_, upper_cause_;
  std::optional<Ticks> now_;
  std::size_t executed_count_ = 0;
};

}  // namespace STN_TICKS
}  // namespace stn
