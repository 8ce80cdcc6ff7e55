#include "request_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>

#include "accel/number_text.hpp"

namespace accel {
namespace {

// Integers up to 2^53 in magnitude are doubles exactly.
constexpr std::int64_t kExact = std::int64_t{1} << 53;

// mantissa 10^exponent, the value of a decimal with no trailing zeros.
struct Decimal {
  std::int64_t mantissa;
  int exponent;
};

// The shortest round-trip decimal of x without printing it, where that is
// N / 10^k with N < 2^52 and k <= 15, the only one of its length: at the
// least k where some N reads back (N / 10^k, both exact, rounds as strtod
// does), N is within one of the rounded x 10^k, so it is among three
// integers; where two of them read back, or the decimals of k digits are
// denser than the doubles, it answers nothing and the text decides. The
// text costs tens of microseconds in WebAssembly (printf and strtod with
// software long doubles), more than a sweep's band itself.
std::optional<Decimal> short_decimal(double x) {
  if (x == 0) return Decimal{0, 0};
  const double m = std::abs(x);
  if (!std::isfinite(m)) return std::nullopt;
  const double ulp = std::nextafter(m, HUGE_VAL) - m;
  double power = 1;
  for (int k = 0; k <= 15; ++k, power *= 10) {
    const double y = m * power;
    if (!(y < 0x1p52) || ulp * power >= 2) return std::nullopt;
    const double n = std::nearbyint(y);
    int valid = 0;
    double found = 0;
    for (const double candidate : {n - 1, n, n + 1}) {
      if (candidate > 0 && candidate / power == m) {
        ++valid;
        found = candidate;
      }
    }
    if (valid > 1) return std::nullopt;
    if (valid == 0) continue;
    auto mantissa = static_cast<std::int64_t>(found);
    int exponent = -k;
    for (; mantissa % 10 == 0; mantissa /= 10) ++exponent;
    return Decimal{x < 0 ? -mantissa : mantissa, exponent};
  }
  return std::nullopt;
}

// The shortest round-trip text of a finite double ("-1.86", "2", "1e-07",
// "1.5e+20") as a Decimal, or nothing where the text spells more digits than
// the mantissa holds (a large integer written out in full, as 2^65 is).
std::optional<Decimal> decimal_of(double x) {
  if (const auto fast = short_decimal(x)) return fast;
  const std::string text = shortest_text(x);
  Decimal d{0, 0};
  std::size_t i = text[0] == '-' ? 1 : 0;
  int fraction_digits = 0;
  // Zeros are multiplied in only when a nonzero digit follows them, so the
  // trailing zeros of a long integer part ("100000000000000000000") go to
  // the exponent and the mantissa keeps at most 17 digits.
  int zeros = 0;
  bool point = false;
  for (; i < text.size() && text[i] != 'e'; ++i) {
    if (text[i] == '.') {
      point = true;
      continue;
    }
    if (point) ++fraction_digits;
    if (text[i] == '0') {
      ++zeros;
      continue;
    }
    for (; zeros >= 0; --zeros) {
      if (d.mantissa > kExact) return std::nullopt;
      d.mantissa *= 10;
    }
    zeros = 0;
    d.mantissa += text[i] - '0';
  }
  if (i < text.size()) d.exponent = std::atoi(text.c_str() + i + 1);
  d.exponent += zeros - fraction_digits;
  if (text[0] == '-') d.mantissa = -d.mantissa;
  return d;
}

// n 10^k, or nothing once its magnitude would pass limit.
std::optional<std::int64_t> scaled(std::int64_t n, int k, std::int64_t limit) {
  for (; k > 0; --k) {
    if (std::abs(n) > limit / 10) return std::nullopt;
    n *= 10;
  }
  if (std::abs(n) > limit) return std::nullopt;
  return n;
}

// from = F / S and to = T / S with integers F, T and S = 10^k.
struct Fraction {
  std::int64_t from;
  std::int64_t to;
  std::int64_t scale;
};

// The endpoints over one power of ten, each numerator small enough that
// F (n - 1 - i) + T i stays within 2^53, and the divisor S (n - 1) too.
std::optional<Fraction> exact_endpoints(double from, double to, std::int64_t steps) {
  const auto f_text = decimal_of(from);
  const auto t_text = decimal_of(to);
  if (!f_text || !t_text) return std::nullopt;
  const Decimal f = *f_text;
  const Decimal t = *t_text;
  const int exponent = std::min({f.exponent, t.exponent, 0});
  const std::int64_t limit = kExact / steps;
  const auto numerator_from = scaled(f.mantissa, f.exponent - exponent, limit);
  const auto numerator_to = scaled(t.mantissa, t.exponent - exponent, limit);
  const auto scale = scaled(1, -exponent, limit);
  if (!numerator_from || !numerator_to || !scale) return std::nullopt;
  return Fraction{*numerator_from, *numerator_to, *scale};
}

}  // namespace

void request_grid_into(double from, double to, int points, double* grid) {
  const std::int64_t steps = points - 1;
  if (const auto exact = exact_endpoints(from, to, steps)) {
    const auto divisor = static_cast<double>(exact->scale * steps);
    for (std::int64_t i = 0; i < points; ++i) {
      grid[i] = static_cast<double>(exact->from * (steps - i) + exact->to * i) / divisor;
    }
    return;
  }
  const double step = (to - from) / static_cast<double>(steps);
  // A step rounded up (as among subnormals) must not carry a point past the end.
  for (std::int64_t i = 0; i < steps; ++i) grid[i] = std::min(from + step * i, to);
  grid[steps] = to;
}

std::vector<double> request_grid(double from, double to, int points) {
  std::vector<double> grid(points);
  request_grid_into(from, to, points, grid.data());
  return grid;
}

}  // namespace accel
