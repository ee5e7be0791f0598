// libFuzzer target for the network readers (STN_FUZZ_FORMAT picks JSON, DIMACS or both by
// detection): any input must read into a network or fail with stn::Error; what reads is
// then checked, so the algorithms see every network a reader can produce.
#include <cstddef>
#include <cstdint>
#include <string>

#include "stn/consistency.hpp"
#include "stn/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input =
      stn::Input::from_text("fuzz", std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto parsed = stn::read_network(input, stn::FileFormat::STN_FUZZ_FORMAT);
    (void)stn::check_consistency(stn::distance_graph(parsed.network));
  } catch (const stn::Error&) {
    // a clear error is the right answer to bad input
  }
  return 0;
}
