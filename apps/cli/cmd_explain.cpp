#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "stn/controllability.hpp"
#include "stn/controllability_report.hpp"
#include "stn/dijkstra.hpp"
#include "stn/explain.hpp"
#include "stn/json_writer.hpp"
#include "stn/parallel.hpp"
#include "stn/text_table.hpp"

namespace stn_cli {
inline namespace STN_TICKS {

namespace {

struct ExplainOptions {
  std::vector<std::string> arguments;  // FILE [A [B]]
  stn::FileFormat from = stn::FileFormat::automatic;
  stn::ForeignOptions foreign;
  OutputFormat format = OutputFormat::text;
  std::string output;
  bool all = false;
  std::size_t limit = 10;
};

/// Every conflict up to the limit as JSON members of `answer`.
void add_conflicts(stn::JsonBuilder& answer, const stn::Network& network,
                   const stn::Conflicts& conflicts) {
  auto list = stn::JsonBuilder::array();
  for (const auto& cycle : conflicts.cycles) list.item(conflict_json(network, cycle));
  answer.raw("conflicts", list.text()).raw("complete", conflicts.complete ? "true" : "false");
}

/// The conflicts after the first, as text, and how many there are.
std::string more_conflicts(const stn::Network& network, const stn::Conflicts& conflicts) {
  std::string text;
  for (std::size_t k = 1; k < conflicts.cycles.size(); ++k)
    text +=
        "conflict " + std::to_string(k + 1) + ": " + conflict_text(network, conflicts.cycles[k]);
  const auto n = conflicts.cycles.size();
  text += conflicts.complete ? stn::counted(n, "conflict") + " in all\n"
                             : "the first " + stn::counted(n, "conflict") +
                                   " (there may be more: raise --limit)\n";
  return text;
}

stn::TimepointId named(const stn::Network& network, const std::string& name) {
  if (const auto id = network.timepoints.find_once(name)) return *id;
  throw stn::Error("no timepoint " + stn::quote_name(name) + network.timepoints.did_you_mean(name));
}

/// A bound's value as the constraint writes it, for an arc of weight `weight`.
stn::Ticks bound_value(const stn::CycleArc& arc, stn::Ticks weight) {
  return arc.source.is_lower() ? -weight : weight;
}

std::string repairs_text(const stn::Network& network, const std::vector<stn::Repair>& repairs) {
  stn::Table table(5);
  for (const auto* head : {"constraint", "bound", "now", "change to", "by"}) table.add(head);
  for (const auto& r : repairs) {
    table.add(constraint_column(network, r.arc.source.constraint()));
    table.add(r.arc.source.is_lower() ? "lower" : "upper");
    table.add(network.decimal_text(bound_value(r.arc, r.arc.weight)));
    if (!r.weight) {
      table.add("(removing it is not enough)");
      table.add("");
      continue;
    }
    table.add(network.decimal_text(bound_value(r.arc, *r.weight)));
    table.add(network.decimal_text(*r.weight - r.arc.weight));
  }
  return table.text(2);
}

std::string repairs_json(const stn::Network& network, const std::vector<stn::Repair>& repairs) {
  auto list = stn::JsonBuilder::array();
  for (const auto& r : repairs) {
    const auto c = r.arc.source.constraint();
    const auto* annotation = network.annotation(c);
    auto object = stn::JsonBuilder::object();
    object.raw("constraint", std::to_string(c));
    if (annotation != nullptr && !annotation->id.empty()) object.string("id", annotation->id);
    object.string("bound", r.arc.source.is_lower() ? "lower" : "upper")
        .raw("now", network.decimal_text(bound_value(r.arc, r.arc.weight)))
        .raw("to", r.weight ? network.decimal_text(bound_value(r.arc, *r.weight)) : "null")
        .raw("by", r.weight ? network.decimal_text(*r.weight - r.arc.weight) : "null");
    list.item(object.text());
  }
  return list.text();
}

/// Why t(to) - t(from) is bounded above (`upper`) or below, in text.
std::string chain_text(const stn::Network& network, stn::TimepointId from, stn::TimepointId to,
                       const std::optional<stn::Chain>& chain, std::span<const std::string> places,
                       bool upper) {
  const auto& a = network.timepoints.name(upper ? from : to);
  const auto& b = network.timepoints.name(upper ? to : from);
  const auto difference =
      "t(" + network.timepoints.name(to) + ") - t(" + network.timepoints.name(from) + ")";
  if (!chain) {
    return difference + " has no " + (upper ? "upper" : "lower") +
           " bound: no chain of constraints leads from " + a + " to " + b + "\n";
  }
  if (chain->arcs.empty()) return difference + " = 0: the same timepoint\n";
  const auto bound = upper ? chain->bound : -chain->bound;
  return difference + (upper ? " <= " : " >= ") + network.decimal_text(bound) +
         ", the sum of the chain from " + a + " to " + b + (upper ? "" : ", negated") + ":\n" +
         arcs_text(network, chain->arcs, places, true);
}

std::string chain_json(const stn::Network& network, const std::optional<stn::Chain>& chain,
                       std::span<const std::string> places, bool upper) {
  if (!chain) return "null";
  return stn::JsonBuilder::object()
      .raw("bound", network.decimal_text(upper ? chain->bound : -chain->bound))
      .raw("chain", arcs_json(network, chain->arcs, places))
      .text();
}

/// The window of `v` after a virtual origin that precedes every timepoint (schedule's and
/// dispatch's, without an origin): [E, inf), E = -min over u of d(v, u), and the chain from v
/// to the u that gives it (u can run no earlier than that origin, so v no earlier than E).
std::string virtual_window(const stn::Network& network, const stn::DistanceGraph& graph,
                           const stn::DistanceGraph& into, const std::vector<stn::Ticks>& potential,
                           stn::TimepointId v, bool json) {
  stn::Dijkstra dijkstra(graph.size());
  dijkstra.run(graph, stn::reduced_weights(graph, potential), v);
  stn::TimepointId after = v;
  stn::Ticks least = 0;
  for (const auto u : dijkstra.settled()) {
    const auto d =
        stn::add(stn::add(dijkstra.distance(u), stn::negate(potential[v])), potential[u]);
    if (d < least) least = d, after = u;
  }
  const auto& name = network.timepoints.name(v);
  std::optional<stn::Chain> chain;
  if (after != v) chain = stn::ChainFinder(graph, into, potential).shortest(v, after);
  const auto places = chain ? arc_places(network, chain->arcs) : std::vector<std::string>{};
  if (json) {
    return stn::JsonBuilder::object()
               .string("timepoint", name)
               .raw("window", window_json(network, {stn::negate(least), std::nullopt}))
               .raw("after", chain ? stn::json_quote(network.timepoints.name(after)) : "null")
               .raw("lower", chain_json(network, chain, places, false))
               .text() +
           "\n";
  }
  std::string text = name + "'s window is " +
                     network.interval_text(stn::negate(least), std::nullopt) +
                     ", after a virtual origin that precedes every timepoint (the network has "
                     "none); nothing bounds it above";
  if (!chain) return text + ", and no chain of lower bounds puts anything before it\n";
  return text + "; " + network.timepoints.name(after) +
         " runs no earlier than that origin, and:\n" +
         chain_text(network, after, v, chain, places, false);
}

/// An STNU that is consistent when the executive picks every duration: its certificate when it
/// is not dynamically controllable (what explain can say of it), the plain answer when it is;
/// nothing when it is not even consistent (explained as any inconsistent network).
std::optional<int> explain_controllability(const stn::Network& network,
                                           const stn::DistanceGraph& graph,
                                           const ExplainOptions& options) {
  const auto answer = stn::check_dynamic_controllability(network, graph);
  if (answer.inconsistent) return std::nullopt;
  stn::Output out(options.output);
  if (options.format == OutputFormat::json) {
    out << dynamic_json(network, answer) << "\n";
  } else {
    out << dynamic_text(network, answer)
        << (answer.controllable()
                ? "nothing to repair (name two timepoints to see why a bound holds, or one for "
                  "its window)\n"
                : "explain repairs plain consistency, which holds here: what defeats the plan "
                  "are nature's durations marked above; loosen a bound of the cycle, or narrow a "
                  "link it crosses\n");
  }
  out.commit();
  return answer.controllable() ? kExitOk : kExitNo;
}

int run_explain(const ExplainOptions& options) {
  if (options.arguments.size() > 3)
    throw stn::Error("expected FILE and at most two timepoints, got " +
                     std::to_string(options.arguments.size()) + " arguments");
  InputOptions input{options.arguments.empty() ? "-" : options.arguments[0], options.from,
                     options.foreign};
  // Without timepoints named, an STNU is explained as check decides it; a bound or window is
  // explained with its links read as plain constraints (load_network says so).
  const bool whole = options.arguments.size() <= 1;
  const auto network = load_network(input, whole ? Use::stnu : Use::compute);
  const auto graph = stn::distance_graph(network);
  if (whole && network.contingent_count() > 0) {
    if (const auto status = explain_controllability(network, graph, options)) return *status;
  }
  // Both answers search the reversed graph too: a second core builds it during the check.
  stn::DistanceGraph into;
  stn::Consistency consistency;
  stn::parallel_for(2, stn::thread_count(0), [&](unsigned, std::uint32_t task) {
    if (task == 0) consistency = stn::check_network(network, graph);
    if (task == 1) into = stn::reversed(graph);
  });
  const bool json = options.format == OutputFormat::json;
  std::string answer;
  int status = kExitOk;
  if (!consistency.consistent()) {
    const auto fixes = stn::repairs(graph, into, *consistency.cycle);
    std::optional<stn::Conflicts> conflicts;
    if (options.all) conflicts = stn::all_conflicts(graph, *consistency.cycle, options.limit);
    if (json) {
      auto object = stn::JsonBuilder::object();
      object.raw("consistent", "false")
          .raw("negative_cycle", conflict_json(network, *consistency.cycle))
          .raw("repairs", repairs_json(network, fixes));
      if (conflicts) add_conflicts(object, network, *conflicts);
      answer = object.text() + "\n";
    } else {
      answer = (conflicts ? "conflict 1: " : "") + conflict_text(network, *consistency.cycle) +
               (conflicts ? more_conflicts(network, *conflicts) : "") +
               "repairs: each changes one bound, the least that restores consistency with every "
               "other bound as it is\n" +
               repairs_text(network, fixes);
    }
    status = kExitNo;
  } else if (options.arguments.size() <= 1) {
    answer = json ? "{\"consistent\": true}\n"
                  : "consistent: nothing to repair (name two timepoints to see why a bound "
                    "holds, or one for its window)\n";
  } else {
    const auto two = options.arguments.size() == 3;
    if (!two && !network.origin) {
      answer = virtual_window(network, graph, into, consistency.potential,
                              named(network, options.arguments[1]), json);
      stn::Output out(options.output);
      out << answer;
      out.commit();
      return kExitOk;
    }
    const auto from = two ? named(network, options.arguments[1]) : *network.origin;
    const auto to = named(network, options.arguments[two ? 2 : 1]);
    // The two directions are independent searches, one on each core: small on most networks,
    // but long chains (a grid's) make them sweep much of the graph.
    std::optional<stn::Chain> found[2];
    stn::parallel_for(2, stn::thread_count(0), [&](unsigned, std::uint32_t up) {
      stn::ChainFinder chains(graph, into, consistency.potential);
      found[up] = up == 0 ? chains.shortest(from, to) : chains.shortest(to, from);
    });
    const auto& [upper, lower] = found;
    // Where the constraints of both chains are written, in one scan of the input.
    std::vector<stn::CycleArc> arcs;
    for (const auto* chain : {&upper, &lower}) {
      if (*chain) arcs.insert(arcs.end(), (*chain)->arcs.begin(), (*chain)->arcs.end());
    }
    const auto places = arc_places(network, arcs);
    const std::span<const std::string> upper_places(places.data(), upper ? upper->arcs.size() : 0);
    const auto lower_places = std::span<const std::string>(places).subspan(upper_places.size());
    answer =
        json ? stn::JsonBuilder::object()
                       .string("from", network.timepoints.name(from))
                       .string("to", network.timepoints.name(to))
                       .raw("upper", chain_json(network, upper, upper_places, true))
                       .raw("lower", chain_json(network, lower, lower_places, false))
                       .text() +
                   "\n"
             : chain_text(network, from, to, upper, upper_places, true) +
                   (from == to ? "" : chain_text(network, from, to, lower, lower_places, false));
  }
  stn::Output out(options.output);
  out << answer;
  out.commit();
  return status;
}

}  // namespace

void setup_explain(CLI::App& stn, int& status) {
  auto options = std::make_shared<ExplainOptions>();
  auto* command = stn.add_subcommand(
      "explain", "Why a bound or a window holds, and what to relax when nothing works");
  command->footer(
      "stn explain FILE A B   the tightest bounds on t(B) - t(A), each with the chain of input\n"
      "                       constraints that implies it (a shortest path of the distance\n"
      "                       graph, with the running sum)\n"
      "stn explain FILE B     the same from the origin: why B's window is what it is\n"
      "stn explain FILE       on an inconsistent network, the conflict (as `check`) and, for\n"
      "                       each bound on it, the least change to that bound alone that\n"
      "                       restores consistency, smallest first\n"
      "On an inconsistent network every form answers with the conflict and its repairs.\n\n"
      "Exit status: 0 consistent, 1 inconsistent, 2 bad usage or input, 3 internal error.");
  command->add_option("FILE A B", options->arguments,
                      "the network (any format of `stn convert --help`; - for standard input), "
                      "then none, one or two timepoints");
  add_from_option(*command, options->from);
  add_foreign_options(*command, options->foreign);
  add_format_option(*command, options->format,
                    {{"text", OutputFormat::text}, {"json", OutputFormat::json}});
  add_output_option(*command, options->output);
  command->add_flag("--all", options->all,
                    "on an inconsistent network, every minimal conflict (each a different "
                    "negative cycle), up to --limit");
  command
      ->add_option("--limit", options->limit, "how many conflicts --all lists at most (1 or more)")
      ->check(non_negative())
      ->check(CLI::Validator(
          [](const std::string& text) {
            return text.find_first_not_of("0+") == std::string::npos
                       ? std::string("expected 1 or more, got ") + text
                       : std::string();
          },
          "", "positive"))
      ->capture_default_str();
  on_run(*command, options, status, run_explain);
}

}  // namespace STN_TICKS
}  // namespace stn_cli
