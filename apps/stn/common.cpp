#include "stn/common.hpp"

#include <iostream>

#include "stn/json_writer.hpp"
#include "stn/reader.hpp"
#include "stn/table.hpp"

namespace stn_cli {

void add_input_options(CLI::App& command, InputOptions& options) {
  command.add_option("FILE", options.file, "input network (STN JSON or DIMACS); - or absent: standard input");
  command.add_option("--from", options.from, "input format, detected from the content by default")
      ->check(CLI::IsMember({"auto", "json", "dimacs"}));
}

void add_output_option(CLI::App& command, std::string& path) {
  command.add_option("-o,--output", path, "write the result to FILE (replaced only when complete)");
}

void add_format_option(CLI::App& command, std::string& format, const std::vector<std::string>& choices) {
  format = choices.front();
  command.add_option("--format", format, "output format")->check(CLI::IsMember(choices))->capture_default_str();
}

stn::Network load_network(const InputOptions& options) {
  auto parsed = stn::read_network(stn::Input::open(options.file), stn::parse_format_name(options.from));
  for (const auto& warning : parsed.warnings) std::cerr << "stn: warning: " << warning.located() << "\n";
  return std::move(parsed.network);
}

namespace {

/// The inequality an arc stands for, as the user wrote its constraint.
std::string arc_meaning(const stn::Network& network, const stn::CycleArc& arc) {
  const auto& c = network.constraints[arc.source.constraint()];
  const auto difference = network.timepoints.name(c.to) + " - " + network.timepoints.name(c.from);
  return arc.source.is_lower() ? difference + " >= " + network.format(*c.lower)
                               : difference + " <= " + network.format(*c.upper);
}

std::string constraint_column(const stn::Network& network, std::uint32_t constraint) {
  const auto* annotation = network.annotation(constraint);
  std::string text = "#" + std::to_string(constraint);
  if (annotation != nullptr && !annotation->id.empty()) text += " " + stn::quote_name(annotation->id);
  if (annotation != nullptr && !annotation->label.empty()) text += " (" + annotation->label + ")";
  return text;
}

}  // namespace

std::string conflict_text(const stn::Network& network, const stn::NegativeCycle& cycle) {
  std::vector<Row> rows{{"constraint", "bound", "requires", "arc", "weight"}};
  for (const auto& arc : cycle.arcs) {
    rows.push_back({constraint_column(network, arc.source.constraint()), arc.source.is_lower() ? "lower" : "upper",
                    arc_meaning(network, arc),
                    network.timepoints.name(arc.from) + " -> " + network.timepoints.name(arc.to),
                    network.format(arc.weight)});
  }
  const auto count = cycle.arcs.size();
  return "inconsistent: " + std::to_string(count) + (count == 1 ? " bound conflicts" : " bounds conflict") +
         ": their arcs form a cycle of weight " + network.format(cycle.sum) + " < 0\n" + format_table(rows, 2);
}

std::string conflict_json(const stn::Network& network, const stn::NegativeCycle& cycle) {
  std::string out = "{\"sum\": " + network.format(cycle.sum) + ", \"arcs\": [";
  for (std::size_t i = 0; i < cycle.arcs.size(); ++i) {
    const auto& arc = cycle.arcs[i];
    const auto* annotation = network.annotation(arc.source.constraint());
    out += i == 0 ? "" : ", ";
    out += "{\"from\": " + stn::json_quote(network.timepoints.name(arc.from)) +
           ", \"to\": " + stn::json_quote(network.timepoints.name(arc.to)) +
           ", \"weight\": " + network.format(arc.weight) +
           ", \"constraint\": " + std::to_string(arc.source.constraint());
    if (annotation != nullptr && !annotation->id.empty()) out += ", \"id\": " + stn::json_quote(annotation->id);
    out += std::string(", \"bound\": ") + (arc.source.is_lower() ? "\"lower\"" : "\"upper\"") + "}";
  }
  return out + "]}";
}

std::optional<stn::Consistency> require_consistent(const stn::Network& network, const stn::DistanceGraph& graph) {
  auto result = stn::check_consistency(graph);
  if (result.consistent()) return result;
  stn::Output out("-");
  out << conflict_text(network, *result.cycle);
  out.commit();
  return std::nullopt;
}

}  // namespace stn_cli
