#pragma once
/// Exact time values: int64 ticks of 10^-decimals file units, with checked arithmetic.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace stn {

using Ticks = std::int64_t;

/// The most decimal places a file may use: 10^18 ticks per unit still fit in int64.
inline constexpr int kMaxDecimals = 18;

/// a + b, or an stn::Error naming what overflowed.
[[nodiscard]] Ticks add(Ticks a, Ticks b);
/// -a, or an stn::Error (only INT64_MIN has no negation).
[[nodiscard]] Ticks negate(Ticks a);
/// a + b, or nothing when the sum leaves int64.
[[nodiscard]] std::optional<Ticks> checked_add(Ticks a, Ticks b);
/// a * 10^k for 0 <= k <= kMaxDecimals, or nothing on overflow.
[[nodiscard]] std::optional<Ticks> checked_scale(Ticks a, int k);

/// A decimal number read from its text: value = mantissa * 10^-places, places >= 0, minimal.
struct Decimal {
  Ticks mantissa = 0;
  int places = 0;
};

/// Parses JSON-style number text (`-12.50`, `3e2`, `1E-3`) exactly, never through a double.
/// On failure returns the reason ("not a number", "out of range", ...) instead.
struct DecimalParse {
  std::optional<Decimal> value;
  std::string error;
};
[[nodiscard]] DecimalParse parse_decimal(std::string_view text);

/// `text` in file units as ticks of 10^-decimals, or the reason it cannot be (not a number,
/// out of range, more decimal places than the file uses).
struct TicksParse {
  std::optional<Ticks> value;
  std::string error;
};
[[nodiscard]] TicksParse parse_ticks(std::string_view text, int decimals);

/// Ticks back to file units: 1250 with 3 decimals is "1.25"; no trailing zeros.
[[nodiscard]] std::string format_ticks(Ticks ticks, int decimals);

}  // namespace stn
