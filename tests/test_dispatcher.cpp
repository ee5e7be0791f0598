#include <doctest/doctest.h>

#include "oracle.hpp"
#include "stn/dispatcher.hpp"
#include "stn/executive.hpp"
#include "stn/schedule.hpp"

using namespace stn;

namespace {

/// The input's timepoints' times, once every event of the form has run.
std::vector<Ticks> input_times(const Network& input, const Dispatcher& dispatcher) {
  std::vector<Ticks> times(input.timepoints.size());
  for (TimepointId v = 0; v < times.size(); ++v) times[v] = *dispatcher.time(v);
  if (input.origin) CHECK(times[*input.origin] == 0);
  return times;
}

/// Everything the executive can see, to tell that a refusal changed nothing.
std::vector<std::string> snapshot(const Dispatcher& d, std::size_t n) {
  std::vector<std::string> state;
  for (TimepointId v = 0; v < n; ++v) {
    const auto w = d.window(v);
    state.push_back(std::to_string(d.executed(v)) + ":" + integer_text(w.earliest.value_or(-1)) +
                    ":" + integer_text(w.latest.value_or(-1)));
  }
  for (const auto v : d.enabled()) state.push_back("e" + std::to_string(v));
  return state;
}

}  // namespace

TEST_CASE("dispatcher::every run satisfies every constraint, whatever the choices") {
  std::mt19937_64 rng(16412);
  for (int round = 0; round < 1500; ++round) {
    const auto input = test::random_network(rng, test::consistent_options(round, 2, 3, 8));
    const auto form = dispatchable_form(input, 1);
    CAPTURE(round);
    for (const auto pick :
         {Pick::earliest, Pick::latest, Pick::middle, Pick::random, Pick::random}) {
      Dispatcher dispatcher(form.network, form.windows);
      while (!dispatcher.finished()) {
        const auto step = next_step(dispatcher, pick, rng);
        REQUIRE(step.has_value());
        REQUIRE_FALSE(dispatcher.execute(step->event, step->time).has_value());
      }
      CHECK(satisfies(input, input_times(input, dispatcher)));
    }
  }
}

TEST_CASE(
    "dispatcher::observations outside their window are refused, explained, and change nothing") {
  std::mt19937_64 rng(99);
  int refusals = 0;
  for (int round = 0; round < 1500; ++round) {
    const auto input = test::random_network(
        rng, {.max_timepoints = 8, .consistent = true, .decimals = false, .rigid = round % 2 == 0});
    const auto form = dispatchable_form(input, 1);
    Dispatcher dispatcher(form.network, form.windows);
    while (!dispatcher.finished()) {
      const auto step = next_step(dispatcher, Pick::random, rng);
      REQUIRE(step.has_value());
      const auto w = dispatcher.window(step->event);
      if (w.latest) {
        const auto before = snapshot(dispatcher, form.network.timepoints.size());
        const auto refusal = dispatcher.execute(step->event, *w.latest + 1);
        REQUIRE(refusal.has_value());
        ++refusals;
        CHECK(snapshot(dispatcher, form.network.timepoints.size()) == before);
        // The named constraint, from the event that set the bound, gives exactly that bound;
        // or, when no executed event set it, it is the plan's window relative to the origin.
        bool explains = false;
        for (const auto m : dispatcher.unit(step->event)) {
          explains = explains || (refusal->constraints.empty() && !dispatcher.upper_cause(m) &&
                                  form.windows[m].latest == w.latest);
        }
        for (const auto m : dispatcher.unit(step->event)) {
          if (refusal->constraints.size() != 1) break;
          const auto& c = form.network.constraints[refusal->constraints[0]];
          const auto& cause = dispatcher.upper_cause(m);
          if (!cause || cause->constraint != refusal->constraints[0]) continue;
          const auto t = *dispatcher.time(cause->executed);
          explains =
              explains ||
              (c.from == cause->executed && c.to == m && c.upper && t + *c.upper == *w.latest) ||
              (c.to == cause->executed && c.from == m && c.lower && t - *c.lower == *w.latest);
        }
        CHECK(explains);
      }
      REQUIRE_FALSE(dispatcher.execute(step->event, step->time).has_value());
    }
    CHECK(satisfies(input, input_times(input, dispatcher)));
  }
  CHECK(refusals > 1000);
}

TEST_CASE("dispatcher::the lecture's example") {
  // A -> B [1, 10], C -> B [1, 1], B -> D [1, 1], A -> C [0, inf), origin A.
  auto input = test::make_network(
      {{"A", "B", "1", "10"}, {"C", "B", "1", "1"}, {"B", "D", "1", "1"}, {"A", "C", "0", "-"}});
  input.origin = 0;
  const auto form = dispatchable_form(input, 1);
  Dispatcher dispatcher(form.network, form.windows);
  CHECK(dispatcher.enabled() == std::vector<TimepointId>{0, 2});
  REQUIRE_FALSE(dispatcher.execute(0, 0).has_value());
  // B and D wait for C; C is enabled.
  CHECK(dispatcher.enabled() == std::vector<TimepointId>{2});
  CHECK(dispatcher.execute(1, 3).has_value());  // B before C: refused
  REQUIRE_FALSE(dispatcher.execute(2, 2).has_value());
  CHECK(dispatcher.window(1) == Window{3, 3});
  CHECK(dispatcher.execute(1, 4).has_value());  // B must follow C by exactly 1
  REQUIRE_FALSE(dispatcher.execute(1, 3).has_value());
  REQUIRE_FALSE(dispatcher.execute(3, 4).has_value());
  CHECK(dispatcher.finished());
}
