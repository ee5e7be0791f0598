#include "stn/commands.hpp"
#include "stn/common.hpp"
#include "stn/dimacs_writer.hpp"
#include "stn/json_writer.hpp"

namespace stn_cli {

namespace {

struct ConvertOptions {
  InputOptions input;
  std::string to = "json";
  std::string output;
};

int run_convert(const ConvertOptions& options) {
  const auto network = load_network(options.input);
  stn::Output out(options.output);
  if (options.to == "dimacs") {
    stn::write_dimacs(out, network);
  } else {
    stn::write_json(out, network);
  }
  out.commit();
  return kExitOk;
}

}  // namespace

void setup_convert(CLI::App& stn, int& status) {
  auto options = std::make_shared<ConvertOptions>();
  auto* command = stn.add_subcommand("convert", "Write the same network in another format");
  command->footer(
      "DIMACS output is the distance graph: one `a U V W` line per bound (t(V) - t(U) <= W),\n"
      "with names in `n ID NAME` lines and the tick scale in a `c decimals K` line.\n\n"
      "Exit status: 0 success, 2 bad usage or input, 3 internal error.");
  add_input_options(*command, options->input);
  command->add_option("--to", options->to, "output format")
      ->check(CLI::IsMember({"json", "dimacs"}))
      ->capture_default_str();
  add_output_option(*command, options->output);
  on_run(*command, options, status, run_convert);
}

}  // namespace stn_cli
