#pragma once
/// STN JSON v1 reader (DESIGN.md section 5), streaming through nlohmann-json's SAX interface.

#include <string_view>

#include "stn/reader.hpp"

namespace stn {

/// Parses STN JSON v1. Throws stn::Error with the place of the offending value (no file name).
/// With `plan`, "activities" and "relations" are kept for the plan compiler, not refused.
/// `release` is told how far reading has got.
[[nodiscard]] ParseResult read_json(std::string_view text, bool plan = false,
                                    const PageRelease& release = {});

}  // namespace stn
