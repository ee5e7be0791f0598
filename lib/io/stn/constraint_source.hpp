#pragma once
/// Finding where the constraints of a network read from a file are written, when asked.

#include <memory>

#include "stn/reader.hpp"
#include "stn/tick_width.hpp"

namespace stn {
inline namespace STN_TICKS {

/// The source of the constraints that `read_network` read from `input` in `format` (json or
/// dimacs): it keeps the input (a mapped file only as its descriptor, no pages; a piped text
/// larger than 64 MiB is not kept, and then nothing is returned) and scans it again when asked.
[[nodiscard]] std::shared_ptr<const ConstraintSource> constraint_source(const Input& input,
                                                                        FileFormat format);

/// Offsets where the elements of the top-level "constraints" array of a JSON document start,
/// in order; a document the JSON reader accepted. Exposed for tests.
[[nodiscard]] std::vector<std::size_t> json_constraint_offsets(std::string_view text);

/// Offsets where the `a` lines of a DIMACS text start, in order. Exposed for tests.
[[nodiscard]] std::vector<std::size_t> dimacs_arc_offsets(std::string_view text);

}  // namespace STN_TICKS
}  // namespace stn
