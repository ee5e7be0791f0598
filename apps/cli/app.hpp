#pragma once
/// The command line, built once per tick width (stn/tick_width.hpp): main() runs the int64
/// one, and the 128-bit one when a network needs it.

namespace stn_cli {

/// Parses the command line and runs the command with int64 ticks: its exit status. Throws
/// stn::WiderTicksNeeded, before anything is written, when the input needs wider ticks.
int run_ticks64(int argc, char** argv);
/// The same with 128-bit ticks; never throws.
int run_ticks128(int argc, char** argv);

}  // namespace stn_cli
