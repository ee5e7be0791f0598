#pragma once
/// Running a plan: its dispatchable form with an origin, and an executive that chooses the
/// next event and its time, for offline greedy schedules and online simulations.

#include <random>
#include <vector>

#include "stn/dispatch.hpp"
#include "stn/network.hpp"

namespace stn {

/// The minimal dispatchable network of a consistent plan, with the plan's origin or, when it
/// has none, a virtual origin added before every timepoint (the last timepoint then).
struct DispatchableForm {
  Network network;
  TimepointId origin = 0;
  bool virtual_origin = false;
  std::vector<Window> windows;  ///< relative to the origin, for Dispatcher
};

/// REQUIRES: `input` consistent.
[[nodiscard]] DispatchableForm dispatchable_form(const Network& input, unsigned threads = 0);

enum class Pick { earliest, latest, middle, random };

/// One dispatched unit: its time and the window it had just before.
struct Step {
  TimepointId event = 0;
  Ticks time = 0;
  Window window;
};

/// The next step: among enabled units that can run before every pending deadline, the one
/// that can run first (ties by id), at a time in its window chosen by `pick`. Nothing when
/// finished or stuck.
[[nodiscard]] std::optional<Step> next_step(const Dispatcher& dispatcher, Pick pick,
                                            std::mt19937_64& rng);

}  // namespace stn
