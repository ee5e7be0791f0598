#pragma once
/// Seeded, reproducible STN families for tests and benchmarks (`stn gen`).

#include <cstdint>
#include <string>

#include "stn/network.hpp"
#include "stn/tick_width.hpp"

namespace stn {
inline namespace STN_TICKS {

enum class Family { random, chains, jobshop, grid, scalefree, chordal };

struct GenerateOptions {
  Family family = Family::random;
  std::uint32_t timepoints = 1000;  ///< random, scalefree, chordal
  /// random: in total; scalefree: constraints / timepoints per new timepoint
  std::uint64_t constraints = 5000;
  /// chains, jobshop: chains (jobs); grid: rows; chordal: the treewidth
  std::uint32_t width = 0;
  std::uint32_t length = 0;        ///< chains, jobshop: per chain (tasks); grid: columns
  std::uint32_t inconsistent = 0;  ///< negative cycles to plant
  bool permute = true;             ///< shuffle timepoint numbers, so that order gives nothing away
  std::uint64_t seed = 1;
};

/// A network of the family, consistent by construction around a hidden schedule, plus the
/// planted negative cycles. Timepoints are named 1..n (permuted unless told otherwise).
[[nodiscard]] Network generate(const GenerateOptions& options);

}  // namespace STN_TICKS
}  // namespace stn
