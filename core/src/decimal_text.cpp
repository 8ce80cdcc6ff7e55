#include "accel/decimal_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

#include "decimal.hpp"

namespace accel {
namespace {

using decimal::Decimal;

// digits + 1 in decimal, "" counting as zero.
std::string increment(std::string digits) {
  for (auto i = digits.size(); i-- > 0;) {
    if (digits[i] != '9') {
      ++digits[i];
      return digits;
    }
    digits[i] = '0';
  }
  return "1" + digits;
}

enum class Rounding { down, up, nearest };

// |d| / 10^unit rounded to an integer by `rounding` (down and up meaning
// toward -inf and +inf for d's sign), as decimal digits ("" for zero).
std::string rounded_units(const Decimal& d, long long unit, Rounding rounding) {
  const long long shift = d.exponent - unit;
  if (shift >= 0) return d.digits.empty() ? "" : d.digits + std::string(shift, '0');
  const auto drop = static_cast<std::size_t>(-shift);
  const std::size_t size = d.digits.size();
  const std::string kept = drop < size ? d.digits.substr(0, size - drop) : "";
  if (d.digits.empty()) return kept;
  // Something nonzero is dropped; its first digit decides a rounding to nearest.
  const char first_dropped = drop <= size ? d.digits[size - drop] : '0';
  const bool away = rounding == Rounding::nearest ? first_dropped >= '5'
                                                  : (rounding == Rounding::up) != d.negative;
  return away ? increment(kept) : kept;
}

std::string fixed_text(const Decimal& d, int decimals, Rounding rounding) {
  const auto k = static_cast<std::size_t>(std::max(decimals, 0));
  std::string scaled = rounded_units(d, -static_cast<long long>(k), rounding);
  const bool zero = scaled.find_first_not_of('0') == std::string::npos;
  if (scaled.size() <= k) scaled.insert(0, k + 1 - scaled.size(), '0');
  if (k > 0) scaled.insert(scaled.size() - k, 1, '.');
  if (d.negative && !zero) scaled.insert(0, 1, '-');
  return scaled;
}

// m.mmmmmme+XX with `decimals` digits after the mantissa's point.
std::string scientific_text(const Decimal& d, int decimals, Rounding rounding) {
  if (d.digits.empty()) return fixed_text(d, decimals, rounding) + "e+00";
  const auto k = static_cast<std::size_t>(std::max(decimals, 0));
  long long exponent = static_cast<long long>(d.digits.size()) + d.exponent - 1;
  std::string mantissa = rounded_units(d, exponent - static_cast<long long>(k), rounding);
  if (mantissa.size() > k + 1) {  // rounded up to the next power of ten
    mantissa.pop_back();
    ++exponent;
  }
  std::string text = d.negative ? "-" : "";
  text += mantissa[0];
  if (k > 0) text.append(".").append(mantissa, 1);
  const std::string power = std::to_string(std::llabs(exponent));
  return text.append(exponent < 0 ? "e-" : "e+").append(power.size() < 2 ? "0" : "").append(power);
}

std::string format_rounded(double value, int decimals, Rounding rounding, Notation notation) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  const Decimal d = decimal::exact(value);
  return notation == Notation::fixed ? fixed_text(d, decimals, rounding)
                                     : scientific_text(d, decimals, rounding);
}

}  // namespace

Result<Interval> decimal_interval(std::string_view text) {
  const auto d = decimal::parse(text);
  if (!d) {
    return InputError{"expected a decimal number such as 0.2 or -1.5e-3, got \"" +
                      std::string(text) + "\""};
  }
  return decimal::enclosure(*d);
}

Notation notation_for(Interval interval) {
  const double largest = std::max(std::fabs(interval.lo), std::fabs(interval.hi));
  const bool holds_zero = interval.lo <= 0 && 0 <= interval.hi;
  return largest >= 1e6 || (!holds_zero && largest < 1e-4) ? Notation::scientific : Notation::fixed;
}

std::string format_down(double value, int decimals, Notation notation) {
  return format_rounded(value, decimals, Rounding::down, notation);
}

std::string format_up(double value, int decimals, Notation notation) {
  return format_rounded(value, decimals, Rounding::up, notation);
}

std::string format_nearest(double value, int decimals, Notation notation) {
  return format_rounded(value, decimals, Rounding::nearest, notation);
}

std::string format_outward(Interval interval, int decimals) {
  const EnclosureText text = format_enclosure(interval, decimals);
  // Appended piece by piece: "[" + std::string trips a false GCC 12 -Wrestrict
  // warning (GCC bug 105329).
  std::string out = "[";
  out += text.lo;
  out += ", ";
  out += text.hi;
  out += "]";
  return out;
}

EnclosureText format_enclosure(Interval enclosure, int decimals) {
  const Notation notation = notation_for(enclosure);
  EnclosureText text{std::nullopt, format_down(enclosure.lo, decimals, notation),
                     format_up(enclosure.hi, decimals, notation)};
  // Rounding is monotone: when both ends round to the same digits, so does
  // every value between them, the exact one included.
  std::string nearest = format_nearest(enclosure.lo, decimals, notation);
  if (nearest == format_nearest(enclosure.hi, decimals, notation)) text.digits = std::move(nearest);
  return text;
}

}  // namespace accel
