#include "stn/executive.hpp"

#include "stn/consistency.hpp"
#include "stn/minimize.hpp"
#include "stn/schedule.hpp"

namespace stn {

DispatchableForm dispatchable_form(const Network& input, unsigned threads) {
  DispatchableForm form;
  const Network* plan = &input;
  Network with_origin;
  if (!input.origin) {
    with_origin = input;
    std::string name = "(origin)";
    while (with_origin.timepoints.find(name)) name = "(" + name + ")";
    const auto origin = with_origin.timepoints.intern(name);
    for (TimepointId v = 0; v < origin; ++v)
      with_origin.add(Constraint{origin, v, 0, std::nullopt});
    with_origin.origin = origin;
    form.virtual_origin = true;
    plan = &with_origin;
  }
  const auto graph = distance_graph(*plan);
  const auto consistency = check_consistency(graph);
  form.network = dispatchable_network(*plan, minimize_fast(graph, consistency.potential, threads));
  form.origin = *plan->origin;
  form.windows = execution_windows({graph, consistency.potential, form.origin});
  return form;
}

std::optional<Step> next_step(const Dispatcher& dispatcher, Pick pick, std::mt19937_64& rng) {
  const auto deadline = dispatcher.deadline();
  std::optional<Step> best;
  Ticks best_start = 0, best_end = 0;
  bool best_bounded = false;
  for (const auto v : dispatcher.enabled()) {
    const auto w = dispatcher.window(v);
    auto start = w.earliest;
    if (const auto now = dispatcher.now(); now && (!start || *now > *start)) start = now;
    auto end = w.latest;
    if (deadline && (!end || *deadline < *end)) end = deadline;
    if (!start) start = end ? std::min<Ticks>(*end, 0) : 0;
    if (end && *start > *end) continue;
    if (!best || *start < best_start) {
      best = Step{v, *start, w};
      best_start = *start;
      best_end = end.value_or(*start);
      best_bounded = end.has_value();
    }
  }
  if (!best || !best_bounded || pick == Pick::earliest) return best;
  if (pick == Pick::latest) best->time = best_end;
  if (pick == Pick::middle) best->time = add(best_start, add(best_end, negate(best_start)) / 2);
  if (pick == Pick::random)
    best->time = std::uniform_int_distribution<Ticks>(best_start, best_end)(rng);
  return best;
}

}  // namespace stn
