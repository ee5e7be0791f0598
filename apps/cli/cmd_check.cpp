#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "stn/json_writer.hpp"
#include "stn/text_table.hpp"

namespace stn_cli {

namespace {

struct CheckOptions {
  InputOptions input;
  OutputFormat format = OutputFormat::text;
  bool quiet = false;
  bool witness = false;
};

std::string consistent_text(const stn::Network& network, const stn::DistanceGraph& graph,
                            const std::vector<stn::Ticks>& schedule) {
  std::string text = "consistent: " + stn::counted(network.timepoints.size(), "timepoint") + ", " +
                     stn::counted(network.constraints.size(), "constraint") + ", " +
                     stn::counted(graph.arcs.size(), "arc") + "\n";
  if (schedule.empty()) return text;
  stn::Table table(2, schedule.size() + 1);
  table.add_row({"timepoint", "time"});
  std::string time;
  for (stn::TimepointId v = 0; v < schedule.size(); ++v) {
    time.clear();
    stn::append_ticks(time, schedule[v], network.decimals);
    table.add_row({network.timepoints.name(v), time});
  }
  return text + "a schedule that satisfies every constraint:\n" + table.text(2);
}

std::string consistent_json(const stn::Network& network, const stn::DistanceGraph& graph,
                            const std::vector<stn::Ticks>& schedule) {
  std::string text =
      "{\"consistent\": true, \"timepoints\": " + std::to_string(network.timepoints.size()) +
      ", \"constraints\": " + std::to_string(network.constraints.size()) +
      ", \"arcs\": " + std::to_string(graph.arcs.size());
  if (!schedule.empty()) {
    text += ", \"schedule\": {";
    for (stn::TimepointId v = 0; v < schedule.size(); ++v) {
      text += (v == 0 ? "" : ", ") + stn::json_quote(network.timepoints.name(v)) + ": " +
              network.decimal_text(schedule[v]);
    }
    text += "}";
  }
  return text + "}\n";
}

int run_check(const CheckOptions& options) {
  const auto network = load_network(options.input);
  const auto graph = stn::distance_graph(network);
  const auto result = stn::check_consistency(graph);
  const bool json = options.format == OutputFormat::json;
  stn::Output out("-");
  if (!result.consistent()) {
    if (!options.quiet) {
      out << (json ? "{\"consistent\": false, \"negative_cycle\": " +
                         conflict_json(network, *result.cycle) + "}\n"
                   : conflict_text(network, *result.cycle));
    }
    out.commit();
    return kExitNo;
  }
  const auto schedule = options.witness
                            ? stn::schedule_from_potentials(result.potential, network.origin)
                            : std::vector<stn::Ticks>{};
  if (!options.quiet) {
    out << (json ? consistent_json(network, graph, schedule)
                 : consistent_text(network, graph, schedule));
  }
  out.commit();
  return kExitOk;
}

}  // namespace

void setup_check(CLI::App& stn, int& status) {
  auto options = std::make_shared<CheckOptions>();
  auto* command = stn.add_subcommand("check", "Decide whether the network can be executed at all");
  command->footer(
      "A network is consistent when its distance graph has no negative cycle. When it has one,\n"
      "check prints the input constraints whose bounds conflict: each with the bound used, the\n"
      "inequality it stands for and its weight; the weights sum below zero.\n\n"
      "Exit status: 0 consistent, 1 inconsistent, 2 bad usage or input, 3 internal error.");
  add_input_options(*command, options->input);
  add_format_option(*command, options->format,
                    {{"text", OutputFormat::text}, {"json", OutputFormat::json}});
  command->add_flag("-q,--quiet", options->quiet, "print nothing: the exit status tells");
  command->add_flag(
      "--witness", options->witness,
      "when consistent, print a schedule that satisfies every constraint (origin at 0)");
  on_run(*command, options, status, run_check);
}

}  // namespace stn_cli
