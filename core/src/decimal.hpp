// Exact decimal numbers inside the core: the value a user typed ("0.2" is
// the real 0.2), its tightest enclosure by doubles, and the little
// arithmetic that error messages need to show a derived value exactly
// (J_min = Jhat - rJ = 1 - 1.2 = -0.2).
//
// Cost. A decimal's tightest doubles are found by comparing it with doubles
// as integers in binary, D 10^E against m 2^e, after deciding by the
// exponent alone whatever lies beyond DBL_MAX or below the smallest
// subnormal. So no integer grows past a few thousand bits, whatever the
// exponent typed (1e-99999999 costs what 1e-300 does), and digits beyond the
// 800th are folded into one sticky digit, which no comparison with a double
// can tell apart (below).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "accel/bounds.hpp"

namespace accel::decimal {

// (-1)^negative * digits * 10^exponent; digits without leading or trailing
// zeros, "" being zero.
struct Decimal {
  bool negative = false;
  std::string digits;
  long long exponent = 0;

  [[nodiscard]] bool zero() const { return digits.empty(); }
  // The decimal position just above the leading digit: |x| in [10^(p-1), 10^p).
  [[nodiscard]] long long position() const {
    return static_cast<long long>(digits.size()) + exponent;
  }
};

// [+-]digits[.digits][(e|E)[+-]digits], a digit on either side of the point
// being enough; nothing else (no spaces, inf or nan).
std::optional<Decimal> parse(std::string_view text);

// Every finite double as the decimal it is exactly.
Decimal exact(double x);
// The decimal shortest_text gives, which reads back as x (finite x).
Decimal shortest(double x);

int compare(const Decimal& a, const Decimal& b);
Decimal negated(Decimal x);
// Exact but for a term more than 1200 digits below the other, which counts
// only as a sticky digit (see decimal.cpp): signs and roundings to doubles
// come out as exact.
Decimal sum(const Decimal& a, const Decimal& b);
Decimal product(const Decimal& a, const Decimal& b);

// The tightest interval of doubles containing x (a point when x is a
// double): [DBL_MAX, inf] beyond the largest double, [0, 2^-1074] between
// zero and the smallest subnormal (and their negatives).
Interval enclosure(const Decimal& x);
// x rounded to the nearest double, ties to even; an infinity beyond
// DBL_MAX + half its ulp.
double nearest(const Decimal& x);

// x for a reader: the shortest text of its nearest double where that is a
// normal double, otherwise x itself to at most 17 significant digits in
// scientific notation ("1e-400", "-2.5e+400").
std::string text(const Decimal& x);

}  // namespace accel::decimal
