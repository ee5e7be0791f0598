#include <doctest/doctest.h>

#include <set>

#include "oracle.hpp"
#include "reference_executive.hpp"
#include "stn/algorithms/consistency.hpp"
#include "stn/algorithms/minimize.hpp"
#include "stn/algorithms/schedule.hpp"
#include "stn/execution/dispatcher.hpp"
#include "stn/execution/executive.hpp"
#include "stn/generate/generate.hpp"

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

/// Runs the dispatcher on `form` and the reference on `reference_form` side by side (the same
/// timepoints), and checks after every step
/// that they agree on everything an executive sees: the enabled units, every window, the
/// deadline, the next step, refusals, and the changes the dispatcher reports. Besides the
/// chosen steps, now and then an observation of a random event at a random time.
void lockstep(const DispatchableForm& form, const DispatchableForm& reference_form, Pick pick,
              std::mt19937_64& rng) {
  const auto n = form.network.timepoints.size();
  REQUIRE(reference_form.network.timepoints.size() == n);
  Dispatcher dispatcher(form.network, form.windows);
  test::ReferenceDispatcher reference(reference_form.network, reference_form.windows);
  std::vector<Window> windows(n);
  for (TimepointId v = 0; v < n; ++v) windows[v] = reference.window(v);
  auto enabled = reference.enabled();
  REQUIRE(dispatcher.enabled() == enabled);
  while (!reference.finished()) {
    REQUIRE_FALSE(dispatcher.finished());
    CHECK(dispatcher.deadline() == reference.deadline());
    auto rng_copy = rng;
    const auto step = next_step(dispatcher, pick, rng);
    const auto expected = test::reference_next_step(reference, pick, rng_copy);
    REQUIRE(step.has_value() == expected.has_value());
    if (!step) break;  // stuck alike (an observation ran an event late)
    CHECK(step->event == expected->event);
    CHECK(step->time == expected->time);
    CHECK(step->window == expected->window);
    auto event = step->event;
    auto time = step->time;
    if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) {  // an observation instead
      event = std::uniform_int_distribution<TimepointId>(0, static_cast<TimepointId>(n - 1))(rng);
      time = add(step->time, uniform_ticks(rng, -2, 6));
    }
    const bool refused = reference.refuses(event, time);
    REQUIRE(dispatcher.execute(event, time).has_value() == refused);
    if (refused) continue;
    std::set<TimepointId> narrowed, newly;
    std::size_t differ = 0;  // events whose time or window is not the reference's
    std::optional<TimepointId> first_differing;
    for (TimepointId v = 0; v < n; ++v) {
      const bool same = dispatcher.time(v) == reference.time(v) &&
                        (reference.time(v) || dispatcher.window(v) == reference.window(v));
      if (!same && differ++ == 0) first_differing = v;
      if (reference.time(v)) continue;
      if (reference.window(v) != windows[v]) narrowed.insert(v);
      windows[v] = reference.window(v);
    }
    CHECK_MESSAGE(differ == 0, "first differing event: ", first_differing.value_or(0));
    const auto now_enabled = reference.enabled();
    for (const auto v : now_enabled) {
      if (!std::binary_search(enabled.begin(), enabled.end(), v)) newly.insert(v);
    }
    enabled = now_enabled;
    CHECK(dispatcher.enabled() == enabled);
    CHECK(std::vector<TimepointId>(narrowed.begin(), narrowed.end()) == dispatcher.narrowed());
    CHECK(std::vector<TimepointId>(newly.begin(), newly.end()) == dispatcher.newly_enabled());
  }
  CHECK(dispatcher.finished() == reference.finished());
}

/// The dispatchable form of the first release: a virtual origin added to the plan with an
/// arc from every timepoint, and the whole minimized.
DispatchableForm with_origin_arcs(const Network& input) {
  auto plan = input;
  std::string name = "(origin)";
  while (plan.timepoints.find(name)) name = "(" + name + ")";
  const auto origin = plan.timepoints.intern(name);
  for (TimepointId v = 0; v < origin; ++v) plan.add(Constraint{origin, v, 0, std::nullopt});
  plan.origin = origin;
  const auto graph = distance_graph(plan);
  const auto consistency = check_consistency(graph);
  DispatchableForm form;
  form.network = dispatchable_network(plan, minimize_fast(graph, consistency.potential, 1));
  form.origin = origin;
  form.virtual_origin = true;
  form.windows = execution_windows({graph, consistency.potential, origin});
  return form;
}

}  // namespace

TEST_CASE("dispatcher::agrees with the reference executive, step by step") {
  std::mt19937_64 rng(1998);
  const auto picks = {Pick::earliest, Pick::latest, Pick::middle, Pick::random};
  SUBCASE("small random networks, rigid components among them") {
    for (int round = 0; round < test::scaled(600); ++round) {
      const auto input = test::random_network(rng, test::consistent_options(round, 2, 3, 8));
      const auto form = test::form_of(input);
      CAPTURE(round);
      for (const auto pick : picks) lockstep(form, form, pick, rng);
    }
  }
  SUBCASE("larger plans of every family") {
    const std::vector<GenerateOptions> families = {
        {.family = Family::jobshop, .width = 6, .length = 12},
        {.family = Family::chains, .width = 8, .length = 20},
        {.family = Family::random, .timepoints = 150, .constraints = 450},
        {.family = Family::scalefree, .timepoints = 150, .constraints = 3},
        {.family = Family::grid, .width = 8, .length = 10},
        {.family = Family::chordal, .timepoints = 120, .width = 4},
    };
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      for (auto options : families) {
        options.seed = seed;
        const auto form = test::form_of(generate(options));
        CAPTURE(seed);
        CAPTURE(static_cast<int>(options.family));
        for (const auto pick : picks) lockstep(form, form, pick, rng);
      }
    }
  }
  SUBCASE("plans of thousands of events") {
    std::vector<GenerateOptions> plans = {{.family = Family::chains, .width = 40, .length = 50},
                                          {.family = Family::jobshop, .width = 20, .length = 60}};
    // A share of them under STN_TEST_SCALE (the sanitized build), the first at least.
    plans.resize(static_cast<std::size_t>(test::scaled(static_cast<int>(plans.size()))));
    for (const auto& options : plans) {
      const auto form = test::form_of(generate(options));
      CAPTURE(static_cast<int>(options.family));
      REQUIRE(form.network.timepoints.size() > 1000);
      lockstep(form, form, Pick::random, rng);
    }
  }
}

TEST_CASE("dispatcher::every run satisfies every constraint, whatever the choices") {
  std::mt19937_64 rng(16412);
  for (int round = 0; round < 1500; ++round) {
    const auto input = test::random_network(rng, test::consistent_options(round, 2, 3, 8));
    const auto form = test::form_of(input);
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
    const auto form = test::form_of(input);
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
  const auto form = test::form_of(input);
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

TEST_CASE("executive::dispatchable_form's virtual origin without arcs runs as one with them") {
  std::mt19937_64 rng(2014);
  for (int round = 0; round < 800; ++round) {
    auto input = test::random_network(rng, test::consistent_options(round, 2, 3, 8));
    input.origin.reset();
    const auto form = test::form_of(input);
    const auto reference_form = with_origin_arcs(input);
    REQUIRE(form.virtual_origin);
    CHECK(form.origin == reference_form.origin);
    CHECK(form.windows == reference_form.windows);
    CAPTURE(round);
    for (const auto pick : {Pick::earliest, Pick::latest, Pick::middle, Pick::random})
      lockstep(form, reference_form, pick, rng);
  }
  for (auto options :
       {GenerateOptions{.family = Family::jobshop, .width = 5, .length = 10},
        GenerateOptions{.family = Family::random, .timepoints = 100, .constraints = 300}}) {
    const auto input = generate(options);
    REQUIRE_FALSE(input.origin.has_value());
    const auto form = test::form_of(input);
    const auto reference_form = with_origin_arcs(input);
    CHECK(form.windows == reference_form.windows);
    for (const auto pick : {Pick::earliest, Pick::latest, Pick::random})
      lockstep(form, reference_form, pick, rng);
  }
}
