/// stn: a command-line toolkit for Simple Temporal Networks. Every command runs with int64
/// ticks, and again with 128-bit ticks when its input does not fit them (stn/tick_width.hpp).
/// STN_TICKS=128 in the environment runs the 128-bit build from the start (for tests: every
/// answer must be the same in both).

#include <cstdlib>
#include <string_view>

#include "cli/app.hpp"
#include "stn/tick_width.hpp"

int main(int argc, char** argv) {
  const char* forced = std::getenv("STN_TICKS");
  if (forced != nullptr && std::string_view(forced) == "128")
    return stn_cli::run_ticks128(argc, argv);
  try {
    return stn_cli::run_ticks64(argc, argv);
  } catch (const stn::WiderTicksNeeded&) {
    return stn_cli::run_ticks128(argc, argv);
  }
}
