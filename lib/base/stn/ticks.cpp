#include "stn/ticks.hpp"

#include <charconv>
#include <string>

#include "stn/error.hpp"

namespace stn {

namespace {

constexpr int kMaxExponentDigits = 6;

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

/// The digits of a number in scientific form: value = digits * 10^-places.
struct DigitForm {
  std::string digits;
  long long places = 0;
};

/// Splits `[-]int[.frac][e[+-]exp]` into sign and digit form; false when malformed.
bool split_number(std::string_view text, bool& negative, DigitForm& form) {
  std::size_t i = 0;
  negative = i < text.size() && text[i] == '-';
  if (negative) ++i;
  const std::size_t int_begin = i;
  while (i < text.size() && is_digit(text[i])) form.digits += text[i++];
  if (i == int_begin) return false;
  if (i < text.size() && text[i] == '.') {
    ++i;
    const std::size_t frac_begin = i;
    while (i < text.size() && is_digit(text[i])) form.digits += text[i++];
    if (i == frac_begin) return false;
    form.places = static_cast<long long>(i - frac_begin);
  }
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    const bool exp_negative = i < text.size() && text[i] == '-';
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
    const std::size_t exp_begin = i;
    long long exponent = 0;
    while (i < text.size() && is_digit(text[i])) {
      if (i - exp_begin < kMaxExponentDigits) exponent = exponent * 10 + (text[i] - '0');
      ++i;
    }
    if (i == exp_begin) return false;
    if (i - exp_begin > kMaxExponentDigits) exponent = 10'000'000;  // far out of any range
    form.places -= exp_negative ? -exponent : exponent;
  }
  return i == text.size();
}

}  // namespace

void throw_sum_overflow() {
  throw Error("arithmetic overflow: a sum of bounds leaves the int64 range of ticks");
}

void throw_negation_overflow() {
  throw Error("arithmetic overflow: a negated bound leaves the int64 range of ticks");
}

std::optional<Ticks> checked_scale(Ticks a, int k) {
  for (int i = 0; i < k; ++i) {
    if (__builtin_mul_overflow(a, Ticks{10}, &a)) return std::nullopt;
  }
  return a;
}

DecimalParse parse_decimal(std::string_view text) {
  bool negative = false;
  DigitForm form;
  if (!split_number(text, negative, form)) return {std::nullopt, "not a number"};
  // Trailing zeros after the point carry no information; drop them to keep places minimal.
  while (form.places > 0 && !form.digits.empty() && form.digits.back() == '0') {
    form.digits.pop_back();
    --form.places;
  }
  const auto first = form.digits.find_first_not_of('0');
  if (first == std::string::npos) return {Decimal{0, 0}, {}};  // zero, including -0 and 0e999
  form.digits.erase(0, first);
  if (form.places > kMaxDecimals) {
    return {std::nullopt, "more than " + std::to_string(kMaxDecimals) + " decimal places"};
  }
  if (form.places < 0) {
    if (static_cast<long long>(form.digits.size()) - form.places > 19) {
      return {std::nullopt, "out of range"};
    }
    form.digits.append(static_cast<std::size_t>(-form.places), '0');
    form.places = 0;
  }
  Ticks value = 0;
  for (const char c : form.digits) {
    const Ticks digit = c - '0';
    if (__builtin_mul_overflow(value, Ticks{10}, &value) ||
        __builtin_sub_overflow(value, digit, &value)) {  // accumulate negatively: INT64_MIN fits
      return {std::nullopt, "out of range"};
    }
  }
  if (!negative) {
    if (value == INT64_MIN) return {std::nullopt, "out of range"};
    value = -value;
  }
  return {Decimal{value, static_cast<int>(form.places)}, {}};
}

std::string ticks_text(Ticks ticks, int decimals) {
  std::string text;
  append_ticks(text, ticks, decimals);
  return text;
}

void append_ticks(std::string& out, Ticks ticks, int decimals) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, ticks).ptr;
  if (decimals == 0) return void(out.append(buffer, end));
  const bool negative = ticks < 0;
  std::string_view digits(buffer + (negative ? 1 : 0), end);
  if (negative) out += '-';
  const auto places = static_cast<std::size_t>(decimals);
  if (digits.size() <= places) {
    out += "0.";
    out.append(places - digits.size(), '0');
  } else {
    out.append(digits.substr(0, digits.size() - places));
    out += '.';
  }
  out.append(digits.substr(digits.size() > places ? digits.size() - places : 0));
  while (out.back() == '0') out.pop_back();
  if (out.back() == '.') out.pop_back();
}

}  // namespace stn
