/// stn: a command-line toolkit for Simple Temporal Networks. main() is the one place where
/// errors are caught, printed and turned into exit statuses.

#include <CLI/CLI.hpp>
#include <iostream>
#include <new>

#include "cli/commands.hpp"
#include "stn/error.hpp"

namespace {

constexpr int kExitUsage = 2;
constexpr int kExitInternal = 3;

using Setup = void (*)(CLI::App&, int&);
constexpr Setup kCommands[] = {
    stn_cli::setup_check,    stn_cli::setup_apsp,     stn_cli::setup_minimize,
    stn_cli::setup_schedule, stn_cli::setup_dispatch, stn_cli::setup_dot,
    stn_cli::setup_compile,  stn_cli::setup_convert,  stn_cli::setup_gen,
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "stn: Simple Temporal Networks from the shell: check, apsp, minimize, schedule, dispatch, "
      "dot."};
  app.name("stn");
  app.set_version_flag("--version", std::string("stn ") + STN_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Every command reads FILE (STN JSON or DIMACS, detected), or standard input when FILE is -\n"
      "or absent, and writes to standard output, so stages chain. `stn COMMAND --help` for "
      "more.\n\n"
      "Exit status: 0 success (consistent), 1 the answer is no (inconsistent; the evidence is\n"
      "printed), 2 bad usage or malformed input, 3 internal error.");
  int status = 0;
  for (const auto setup : kCommands) setup(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    const auto subcommands =
        app.get_subcommands([&](const CLI::App* c) { return argc > 1 && c->check_name(argv[1]); });
    const bool unknown_command = argc > 1 && argv[1][0] != '-' && subcommands.empty();
    const std::string message = argc == 1         ? std::string("a command is required")
                                : unknown_command ? "unknown command " + stn::quote_name(argv[1])
                                                  : e.what();
    std::cerr << "stn: error: " << message << "\n(try `stn --help`)\n";
    return kExitUsage;
  } catch (const stn::Error& e) {
    std::cerr << "stn: error: " << e.located() << "\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    std::cerr << "stn: error: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "stn: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return status;
}
