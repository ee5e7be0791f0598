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

/// Throw the stn::Error of an overflowing sum, or negation. Out of line: the checks inline.
[[noreturn]] void throw_sum_overflow();
[[noreturn]] void throw_negation_overflow();

/// a + b, or an stn::Error naming what overflowed. Inline: it is in every inner loop.
[[nodiscard]] inline Ticks add(Ticks a, Ticks b) {
  Ticks sum = 0;
  if (__builtin_add_overflow(a, b, &sum)) [[unlikely]]
    throw_sum_overflow();
  return sum;
}
/// -a, or an stn::Error (only INT64_MIN has no negation).
[[nodiscard]] inline Ticks negate(Ticks a) {
  Ticks result = 0;
  if (__builtin_sub_overflow(Ticks{0}, a, &result)) [[unlikely]]
    throw_negation_overflow();
  return result;
}
/// a + b, or nothing when the sum leaves int64.
[[nodiscard]] inline std::optional<Ticks> checked_add(Ticks a, Ticks b) {
  Ticks sum = 0;
  if (__builtin_add_overflow(a, b, &sum)) return std::nullopt;
  return sum;
}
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

/// Ticks back to file units: 1250 with 3 decimals is "1.25"; no trailing zeros.
[[nodiscard]] std::string ticks_text(Ticks ticks, int decimals);
/// The same, appended to `out` (writers of millions of bounds: no string per number).
void append_ticks(std::string& out, Ticks ticks, int decimals);

}  // namespace stn
