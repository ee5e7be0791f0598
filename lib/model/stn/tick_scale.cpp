#include "stn/tick_scale.hpp"

#include <algorithm>

namespace stn {

namespace {

std::string named(std::string_view what, Decimal value) {
  const auto text = ticks_text(value.mantissa, value.places);
  return what.empty() ? text : std::string(what) + " " + text;
}

/// `value` at the network's scale, or nothing when it has more places or leaves int64. Bounds
/// are negated to become arcs, so INT64_MIN is out of range too.
std::optional<Ticks> scaled(const Network& network, Decimal value) {
  if (value.places > network.decimals) return std::nullopt;
  const auto ticks = checked_scale(value.mantissa, network.decimals - value.places);
  if (!ticks || *ticks == INT64_MIN) return std::nullopt;
  return ticks;
}

}  // namespace

std::optional<std::string> raise_decimals(Network& network, int places) {
  if (places <= network.decimals) return std::nullopt;
  if (const auto overflow = network.rescale(places)) {
    return "with " + std::to_string(places) + " decimal places, a bound of constraint " +
           network.describe(*overflow) + " no longer fits in int64 ticks";
  }
  return std::nullopt;
}

TicksOrWhy ticks_at_scale(const Network& network, Decimal value, std::string_view what) {
  if (const auto ticks = scaled(network, value)) return {ticks, {}};
  if (value.places > network.decimals) {
    return {std::nullopt, named(what, value) + " has more decimal places than the network's " +
                              std::to_string(network.decimals)};
  }
  return {std::nullopt, named(what, value) + " does not fit in int64 ticks at " +
                            std::to_string(network.decimals) + " decimal places"};
}

TicksOrWhy to_ticks(Network& network, Decimal value, std::string_view what) {
  if (auto why = raise_decimals(network, value.places)) return {std::nullopt, std::move(*why)};
  return ticks_at_scale(network, value, what);
}

IntervalTicks to_ticks(Network& network, const WrittenInterval& written) {
  const auto places = [](const std::optional<Decimal>& d) { return d ? d->places : 0; };
  IntervalTicks result;
  if (auto why = raise_decimals(network, std::max(places(written.lower), places(written.upper)))) {
    result.why = std::move(*why);
    result.failed_upper = places(written.upper) > places(written.lower);
    return result;
  }
  for (const bool upper : {false, true}) {
    const auto& side = upper ? written.upper : written.lower;
    if (!side) continue;
    // The reader's inner loop: the words are made only when the number does not fit.
    const auto ticks = scaled(network, *side);
    if (!ticks) {
      result.why = ticks_at_scale(network, *side).why;
      result.failed_upper = upper;
      return result;
    }
    (upper ? result.upper : result.lower) = *ticks;
  }
  return result;
}

std::optional<std::string> sums_out_of_range(const Network& network) {
  __extension__ using Wide = unsigned __int128;
  // A path sum plus two potentials (themselves path sums) stays below 2^63.
  constexpr Wide kLimit = Wide{1} << 61;
  Wide total = 0;
  Ticks largest = 0;
  for (const auto& c : network.constraints) {
    for (const auto bound : {c.lower, c.upper}) {
      if (!bound) continue;
      const auto magnitude = *bound < 0 ? -*bound : *bound;  // bounds are never INT64_MIN
      total += static_cast<Wide>(magnitude);
      largest = std::max(largest, magnitude);
    }
  }
  if (std::min(total, static_cast<Wide>(largest) * network.timepoints.size()) <= kLimit)
    return std::nullopt;
  return "the bounds are too large to compute with exactly: with bounds up to " +
         network.decimal_text(largest) + ", paths through " +
         std::to_string(network.timepoints.size()) +
         " timepoints can sum beyond int64 ticks (2^61 of them, with room for the algorithms)";
}

}  // namespace stn
