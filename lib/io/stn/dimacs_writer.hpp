#pragma once
/// DIMACS shortest-path text: `p sp N M`, one `a U V W` per arc, names as `n ID NAME`.

#include "stn/network.hpp"
#include "stn/output.hpp"
#include "stn/tick_width.hpp"

namespace stn {
inline namespace STN_TICKS {

/// Writes the distance graph of `network`. Weights are ticks; a `c decimals K` line records
/// the scale, and `c name`, `c units`, `c origin` the header, so stn reads it back exactly.
void write_dimacs(Output& out, const Network& network);

}  // namespace STN_TICKS
}  // namespace stn
