#include "cli/commands.hpp"
#include "cli/common.hpp"

namespace stn_cli {

namespace {

struct ConvertOptions {
  InputOptions input;
  stn::FileFormat to = stn::FileFormat::json;
  std::string output;
};

int run_convert(const ConvertOptions& options) {
  write_network(load_network(options.input, Use::convert), options.to, options.output);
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
  add_to_option(*command, options->to);
  add_output_option(*command, options->output);
  on_run(*command, options, status, run_convert);
}

}  // namespace stn_cli
