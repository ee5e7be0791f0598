// libFuzzer target for the plan compiler: RMPL text and JSON plans (detected as stn compile
// does) must compile or fail with stn::Error.
#include <cstddef>
#include <cstdint>
#include <string>

#include "stn/consistency.hpp"
#include "stn/plan.hpp"
#include "stn/rmpl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto input = stn::Input::from_text("fuzz", text);
  try {
    const auto first = text.find_first_not_of(" \t\r\n");
    const bool json = first != std::string::npos && text[first] == '{';
    const auto network =
        json ? stn::compile_json_plan(input, {}).network : stn::compile_rmpl(input);
    (void)stn::check_consistency(stn::distance_graph(network));
  } catch (const stn::Error&) {
  }
  return 0;
}
