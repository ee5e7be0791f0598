#include "stn/dispatch.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <thread>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "stn/error.hpp"
#include "stn/input.hpp"
#include "stn/json_writer.hpp"
#include "stn/text_table.hpp"

namespace stn_cli {

namespace {

struct DispatchOptions {
  InputOptions input;
  bool simulate = false;
  PickOptions pick;
  std::vector<std::string> delays;
  std::string noise;
  std::string observe;
  bool realtime = false;
  double time_scale = 1.0;
  int decimals = 3;
  std::string format;
  unsigned threads = 0;
};

/// Prints the trace, as text lines or JSON lines, one per dispatched unit.
class Trace {
 public:
  Trace(const stn::DispatchableForm& form, const stn::Dispatcher& dispatcher, bool json)
      : form_(form), dispatcher_(dispatcher), json_(json), out_("-") {}

  /// Remembers the windows before a step, to report what it changed.
  void before() {
    windows_.clear();
    for (stn::TimepointId v = 0; v < form_.network.timepoints.size(); ++v) {
      if (!dispatcher_.executed(v)) windows_.emplace(v, dispatcher_.window(v));
    }
  }
  void step(stn::TimepointId event, const stn::Window& window, const std::string& note,
            bool with_enabled);
  void refused(const std::string& event, const std::string& time, const stn::Refusal& refusal);
  [[nodiscard]] std::string enabled_list() const;
  void line(const std::string& text) {
    out_ << (json_ ? text : stn::printable(text)) << "\n";
    out_.flush();
  }

 private:
  [[nodiscard]] std::string name(stn::TimepointId v) const {
    return form_.network.timepoints.name(v);
  }
  [[nodiscard]] std::string constraint_text(std::uint32_t c) const;

  const stn::DispatchableForm& form_;
  const stn::Dispatcher& dispatcher_;
  bool json_;
  stn::Output out_;
  std::map<stn::TimepointId, stn::Window> windows_;
};

std::string Trace::enabled_list() const {
  std::string text;
  for (const auto v : dispatcher_.enabled()) {
    const auto w = window_text(form_.network, dispatcher_.window(v));
    const auto j = window_json(form_.network, dispatcher_.window(v));
    text += (text.empty() ? ""
             : json_      ? ", "
                          : ", ") +
            (json_ ? stn::json_quote(name(v)) + ": " + j : name(v) + " " + w);
  }
  return text;
}

std::string Trace::constraint_text(std::uint32_t c) const {
  const auto& net = form_.network;
  const auto& k = net.constraints[c];
  const auto* a = net.annotation(c);
  const auto id = a != nullptr && !a->id.empty() ? stn::quote_name(a->id) + " " : std::string();
  return id + name(k.from) + " -> " + name(k.to) + " " + window_text(net, {k.lower, k.upper});
}

void Trace::step(stn::TimepointId event, const stn::Window& window, const std::string& note,
                 bool with_enabled) {
  const auto& net = form_.network;
  const auto time = net.format(*dispatcher_.time(event));
  std::string members, updates;
  for (const auto m : dispatcher_.unit(event))
    members += (members.empty() ? ""
                : json_         ? ", "
                                : "+") +
               (json_ ? stn::json_quote(name(m)) : name(m));
  for (const auto& [v, old] : windows_) {
    if (dispatcher_.executed(v) || dispatcher_.window(v) == old) continue;
    updates += (updates.empty() ? "" : ", ") +
               (json_ ? stn::json_quote(name(v)) + ": " + window_json(net, dispatcher_.window(v))
                      : name(v) + " " + window_text(net, dispatcher_.window(v)));
  }
  if (json_) {
    line("{\"time\": " + time + ", \"events\": [" + members +
         "], \"window\": " + window_json(net, window) +
         (note.empty() ? "" : ", \"note\": " + stn::json_quote(note)) + ", \"updates\": {" +
         updates + "}" + (with_enabled ? ", \"enabled\": {" + enabled_list() + "}" : "") + "}");
    return;
  }
  line(time + "  " + members + "  window " + window_text(net, window) +
       (note.empty() ? "" : "  (" + note + ")") + (updates.empty() ? "" : "  ->  " + updates));
  if (with_enabled)
    line("enabled: " + (dispatcher_.finished() ? std::string("(all executed)") : enabled_list()));
}

void Trace::refused(const std::string& event, const std::string& time,
                    const stn::Refusal& refusal) {
  std::string constraints;
  for (const auto c : refusal.constraints)
    constraints += (constraints.empty() ? "" : "; ") + constraint_text(c);
  if (json_) {
    line("{\"refused\": " + stn::json_quote(event) + ", \"time\": " + time +
         ", \"reason\": " + stn::json_quote(refusal.reason) + ", \"violates\": [" +
         (constraints.empty() ? "" : stn::json_quote(constraints)) + "]}");
    return;
  }
  line("refused: " + event + " at " + time + ": " + refusal.reason +
       (constraints.empty() ? "" : " (violates " + constraints + ")"));
}

/// --delay EVENT=+VALUE, in ticks, by event.
std::map<stn::TimepointId, stn::Ticks> parse_delays(const std::vector<std::string>& delays,
                                                    const stn::Network& network) {
  std::map<stn::TimepointId, stn::Ticks> result;
  for (const auto& text : delays) {
    const auto equals = text.rfind('=');
    if (equals == std::string::npos)
      throw stn::Error("--delay: expected EVENT=+VALUE, got " + stn::quote_name(text));
    const auto event = network.timepoints.find(text.substr(0, equals));
    if (!event)
      throw stn::Error("--delay: unknown event " + stn::quote_name(text.substr(0, equals)));
    auto value = text.substr(equals + 1);
    if (!value.empty() && value[0] == '+') value.erase(0, 1);
    const auto ticks = stn::parse_ticks(value, network.decimals);
    if (!ticks.value)
      throw stn::Error("--delay: " + stn::quote_name(text) + ": the delay is " + ticks.error);
    result[*event] = *ticks.value;
  }
  return result;
}

int simulate(const DispatchOptions& options, const stn::DispatchableForm& form,
             stn::Dispatcher& dispatcher, Trace& trace) {
  const auto& net = form.network;
  const auto delays = parse_delays(options.delays, net);
  const auto noise = options.noise.empty() ? stn::TicksParse{0, {}}
                                           : stn::parse_ticks(options.noise, net.decimals);
  if (!noise.value || *noise.value < 0)
    throw stn::Error("--noise: expected a non-negative time, got " +
                     stn::quote_name(options.noise));
  std::mt19937_64 rng(options.pick.seed);
  const auto started = std::chrono::steady_clock::now();
  while (!dispatcher.finished()) {
    const auto step = stn::next_step(
        dispatcher, options.realtime ? stn::Pick::earliest : pick_named(options.pick.pick), rng);
    if (!step) throw std::logic_error("the dispatcher got stuck");
    auto time = step->time;
    std::string note;
    if (const auto it = delays.find(step->event); it != delays.end() && it->second != 0) {
      time = stn::add(time, it->second),
      note = "planned " + net.format(step->time) + ", delayed by " + net.format(it->second);
    }
    if (*noise.value > 0)
      time = stn::add(time, std::uniform_int_distribution<stn::Ticks>(0, *noise.value)(rng));
    if (time != step->time && note.empty()) note = "planned " + net.format(step->time);
    if (options.realtime)
      std::this_thread::sleep_until(
          started + std::chrono::duration<double>(static_cast<double>(time) * options.time_scale /
                                                  std::pow(10.0, net.decimals)));
    trace.before();
    if (const auto refusal = dispatcher.execute(step->event, time)) {
      trace.refused(net.timepoints.name(step->event), net.format(time), *refusal);
      return kExitNo;
    }
    if (options.realtime) {
      for (const auto m : dispatcher.unit(step->event))
        trace.line(net.format(time) + " " + net.timepoints.name(m));
    } else {
      trace.step(step->event, step->window, note, false);
    }
  }
  return kExitOk;
}

int observe(const DispatchOptions& options, const stn::DispatchableForm& form,
            stn::Dispatcher& dispatcher, Trace& trace) {
  const auto& net = form.network;
  const auto input = stn::Input::open(options.observe);
  const auto text = input.text();
  std::size_t start = 0;
  int status = kExitOk;
  for (std::uint64_t line_number = 1; start < text.size(); ++line_number) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    auto line = text.substr(start, end - start);
    start = end + 1;
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
      line.remove_suffix(1);
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) continue;
    const auto space = line.find_last_of(" \t");
    if (space == std::string_view::npos || space < first) {
      throw stn::Error("expected `EVENT TIME`, got " + stn::quote_name(line),
                       {line_number, first + 1}, input.name());
    }
    const auto name = line.substr(first, line.find_last_not_of(" \t", space) + 1 - first);
    const auto event = net.timepoints.find(name);
    if (!event)
      throw stn::Error("unknown event " + stn::quote_name(name), {line_number, first + 1},
                       input.name());
    const auto time = stn::parse_ticks(line.substr(space + 1), net.decimals);
    if (!time.value) {
      throw stn::Error("the time " + stn::quote_name(line.substr(space + 1)) + " is " + time.error,
                       {line_number, space + 2}, input.name());
    }
    const auto window = dispatcher.window(*event);
    trace.before();
    if (const auto refusal = dispatcher.execute(*event, *time.value)) {
      trace.refused(std::string(name), net.format(*time.value),
                    *refusal);  // the state stays as it was
      status = kExitNo;
      continue;
    }
    trace.step(*event, window, "", true);
  }
  return status;
}

int run_dispatch(const DispatchOptions& options) {
  auto network = load_network(options.input);
  if (options.decimals > network.decimals) {
    if (options.decimals > stn::kMaxDecimals)
      throw stn::Error("--decimals: at most " + std::to_string(stn::kMaxDecimals));
    if (const auto overflow = network.rescale(options.decimals)) {
      throw stn::Error("--decimals " + std::to_string(options.decimals) +
                       ": a bound of constraint " + network.describe(*overflow) +
                       " no longer fits in int64 ticks; use fewer decimals");
    }
  }
  const auto graph = stn::distance_graph(network);
  if (!require_consistent(network, graph)) return kExitNo;
  if (options.time_scale <= 0) throw stn::Error("--time-scale must be positive");
  const auto form = stn::dispatchable_form(network, options.threads);
  stn::Dispatcher dispatcher(form.network, form.windows);
  Trace trace(form, dispatcher, options.format == "json");
  if (form.virtual_origin)
    (void)dispatcher.execute(form.origin, 0);  // it precedes everything, at 0
  if (!options.observe.empty())
    trace.line(options.format == "json" ? "{\"enabled\": {" + trace.enabled_list() + "}}"
                                        : "enabled: " + trace.enabled_list());
  return options.observe.empty() ? simulate(options, form, dispatcher, trace)
                                 : observe(options, form, dispatcher, trace);
}

}  // namespace

void setup_dispatch(CLI::App& stn, int& status) {
  auto options = std::make_shared<DispatchOptions>();
  auto* command = stn.add_subcommand(
      "dispatch", "Execute the plan online, event by event, as real times are observed");
  command->footer(
      "The dispatcher of Muscettola, Morris & Tsamardinos (1998) on the minimal dispatchable\n"
      "network: an event runs only when enabled (every event it must follow over a negative edge\n"
      "has run) and active (now is inside its window); each run is propagated to its neighbours.\n"
      "Simultaneous events (joined by [0, 0]) run together. Times are relative to the origin\n"
      "(at 0); without an origin, a virtual one precedes every event.\n"
      "  --simulate (default)  a clock runs the plan; --pick chooses times, --delay and --noise\n"
      "                        perturb them to show what the flexibility absorbs\n"
      "  --observe FILE        reads `EVENT TIME` lines (- for standard input); after each, the\n"
      "                        enabled events and their windows; a refused one changes nothing\n"
      "                        (the run goes on and exits 1)\n"
      "  --realtime            prints `TIME EVENT` when each event is due on the wall clock\n"
      "                        (--time-scale seconds per unit), for pipelines to act on\n\n"
      "Exit status: 0 success, 1 inconsistent plan or a refused execution (the violated\n"
      "constraint is named), 2 bad usage or input, 3 internal error.");
  add_input_options(*command, options->input);
  command->add_flag("--simulate", options->simulate,
                    "run the plan on a simulated clock (the default)");
  add_pick_options(*command, options->pick);
  command
      ->add_option("--delay", options->delays,
                   "EVENT=+VALUE: run EVENT that much after its planned time (repeatable)")
      ->allow_extra_args(false);
  command->add_option("--noise", options->noise,
                      "delay every event by a random time in [0, VALUE] (with --seed)");
  command->add_option("--observe", options->observe,
                      "read observed `EVENT TIME` lines from FILE (- for standard input)");
  command->add_flag("--realtime", options->realtime,
                    "emit each event when its time comes on the wall clock");
  command->add_option("--time-scale", options->time_scale, "seconds of wall clock per time unit")
      ->capture_default_str();
  command
      ->add_option("--decimals", options->decimals, "decimal places of observed times and delays")
      ->capture_default_str();
  add_format_option(*command, options->format, {"text", "json"});
  command->add_option("--threads", options->threads,
                      "threads for the dispatchable form (0: all cores)");
  on_run(*command, options, status, run_dispatch);
}

}  // namespace stn_cli
