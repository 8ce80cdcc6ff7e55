#include "accel/decimal_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace accel {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Beyond this, a decimal exponent only tells "far outside the double range".
constexpr long long kExponentLimit = 1'000'000'000'000;

// sign * digits * 10^exponent; digits without leading or trailing zeros
// ("" is zero), so two decimals compare by position, then digit by digit.
struct Decimal {
  bool negative = false;
  std::string digits;
  long long exponent = 0;
};

void strip_zeros(Decimal& d) {
  const auto first = d.digits.find_first_not_of('0');
  if (first == std::string::npos) {
    d.digits.clear();
    d.exponent = 0;
    return;
  }
  const auto last = d.digits.find_last_not_of('0');
  d.exponent += static_cast<long long>(d.digits.size() - 1 - last);
  d.digits = d.digits.substr(first, last + 1 - first);
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::optional<Decimal> parse_decimal(std::string_view text) {
  Decimal d;
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) d.negative = text[i++] == '-';
  bool point = false;
  long long fraction_digits = 0;
  for (; i < text.size(); ++i) {
    if (is_digit(text[i])) {
      d.digits += text[i];
      if (point) ++fraction_digits;
    } else if (text[i] == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (d.digits.empty()) return std::nullopt;
  long long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool negative_exponent = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative_exponent = text[i++] == '-';
    if (i == text.size()) return std::nullopt;
    for (; i < text.size() && is_digit(text[i]); ++i) {
      exponent = std::min(exponent * 10 + (text[i] - '0'), kExponentLimit);
    }
    if (negative_exponent) exponent = -exponent;
  }
  if (i != text.size()) return std::nullopt;
  d.exponent = exponent - fraction_digits;
  strip_zeros(d);
  return d;
}

// A nonnegative integer in little-endian base-10^9 limbs.
using Limbs = std::vector<std::uint64_t>;
constexpr std::uint64_t kLimb = 1'000'000'000;

// factor <= 2^32, so limb * factor + carry stays below 2^64.
void multiply(Limbs& n, std::uint64_t factor) {
  std::uint64_t carry = 0;
  for (auto& limb : n) {
    const std::uint64_t v = limb * factor + carry;
    limb = v % kLimb;
    carry = v / kLimb;
  }
  for (; carry != 0; carry /= kLimb) n.push_back(carry % kLimb);
}

void multiply_power(Limbs& n, std::uint64_t base, int power) {
  std::uint64_t batch = 1;
  int batch_power = 0;
  while (batch * base <= (std::uint64_t{1} << 32)) {
    batch *= base;
    ++batch_power;
  }
  for (; power >= batch_power; power -= batch_power) multiply(n, batch);
  for (; power > 0; --power) multiply(n, base);
}

// Every double is m 2^e with an integer m, hence m 5^-e 10^e when e < 0.
Decimal exact_decimal(double x) {
  Decimal d;
  d.negative = std::signbit(x);
  if (x == 0) return d;
  int e = 0;
  std::uint64_t m = static_cast<std::uint64_t>(std::ldexp(std::frexp(std::fabs(x), &e), 53));
  e -= 53;
  for (; m % 2 == 0; m /= 2) ++e;
  Limbs n{m % kLimb, m / kLimb};
  if (e >= 0) {
    multiply_power(n, 2, e);
  } else {
    multiply_power(n, 5, -e);
    d.exponent = e;
  }
  while (n.back() == 0) n.pop_back();
  d.digits = std::to_string(n.back());
  for (std::size_t i = n.size() - 1; i-- > 0;) {
    const std::string limb = std::to_string(n[i]);
    d.digits += std::string(9 - limb.size(), '0') + limb;
  }
  strip_zeros(d);
  return d;
}

int compare(const Decimal& a, const Decimal& b) {
  const int sa = a.digits.empty() ? 0 : (a.negative ? -1 : 1);
  const int sb = b.digits.empty() ? 0 : (b.negative ? -1 : 1);
  if (sa != sb || sa == 0) return sa < sb ? -1 : (sa > sb ? 1 : 0);
  const long long pa = static_cast<long long>(a.digits.size()) + a.exponent;
  const long long pb = static_cast<long long>(b.digits.size()) + b.exponent;
  // Without trailing zeros, a digit string that is a prefix of the other is smaller.
  const int magnitude = pa != pb ? (pa < pb ? -1 : 1) : a.digits.compare(b.digits);
  return sa * (magnitude < 0 ? -1 : (magnitude > 0 ? 1 : 0));
}

double down(double x) { return std::nextafter(x, -kInf); }
double up(double x) { return std::nextafter(x, kInf); }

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
  const Decimal d = exact_decimal(value);
  return notation == Notation::fixed ? fixed_text(d, decimals, rounding)
                                     : scientific_text(d, decimals, rounding);
}

}  // namespace

Result<Interval> decimal_interval(std::string_view text) {
  const auto d = parse_decimal(text);
  if (!d) {
    return InputError{"expected a decimal number such as 0.2 or -1.5e-3, got \"" +
                      std::string(text) + "\""};
  }
  // strtod only guesses (and sees no decimal point, so no locale); the exact
  // comparisons below move the guess to the double just below or at d.
  const std::string plain = std::string(d->negative ? "-" : "") +
                            (d->digits.empty() ? "0" : d->digits) + "e" +
                            std::to_string(d->exponent);
  double r = std::clamp(std::strtod(plain.c_str(), nullptr), -kMax, kMax);
  while (compare(*d, exact_decimal(r)) < 0) {
    if (r == -kMax) return Interval{-kInf, -kMax};
    r = down(r);
  }
  while (r < kMax && compare(*d, exact_decimal(up(r))) >= 0) r = up(r);
  if (compare(*d, exact_decimal(r)) == 0) return Interval{r, r};
  return Interval{r, up(r)};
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
