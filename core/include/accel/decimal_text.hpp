// Decimal numbers in and out of certified mode, decided exactly.
//
// A user who types 0.2 means the real number 0.2, which no double equals.
// decimal_interval gives the tightest interval of doubles containing it (a
// point when it is a double), to pass to IntervalParameterSet::set. The
// formatters print a double rounded outward at a fixed number of decimals, so
// a printed certified interval still contains the truth, and say when the
// exact value's digits are known. Both compare against
// the exact decimal expansion of a double (every double has a finite one),
// never against printf's or strtod's rounding.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "accel/bounds.hpp"
#include "accel/result.hpp"

namespace accel {

// Accepts [+-]digits[.digits][(e|E)[+-]digits], a digit on either side of the
// point being enough (".5", "5."); no spaces, no inf or nan. A decimal beyond
// DBL_MAX gives [DBL_MAX, inf]; one between zero and the smallest subnormal
// gives [0, 2^-1074] (or its negative).
Result<Interval> decimal_interval(std::string_view text);

// How a number is written: fixed, "-0.583334", or scientific, "1.000000e+300"
// (`decimals` digits after the mantissa's point, at least two exponent digits).
enum class Notation { fixed, scientific };

// The notation of a readout, so that its width is bounded whatever the
// magnitude: scientific when the interval reaches 1e6, or lies away from zero
// below 1e-4; fixed otherwise (an interval around zero, as at a kink, reads
// 0.000000 rather than its rounding noise).
Notation notation_for(Interval interval);

// value rounded down (toward -inf), up (toward +inf) or to nearest (half away
// from zero) with `decimals` digits after the point ("inf" for an infinity).
std::string format_down(double value, int decimals, Notation notation = Notation::fixed);
std::string format_up(double value, int decimals, Notation notation = Notation::fixed);
std::string format_nearest(double value, int decimals, Notation notation = Notation::fixed);

// A certified value for a reader: its enclosure rounded outward in the
// enclosure's notation, and the digits the exact value rounds to when both
// ends round to them, so that an exact 1.2 reads 1.200000 rather than
// [1.199999, 1.200001].
struct EnclosureText {
  std::optional<std::string> digits;
  std::string lo;  // enclosure.lo rounded down
  std::string hi;  // enclosure.hi rounded up
};
EnclosureText format_enclosure(Interval enclosure, int decimals);

// "[lo, hi]" rounded outward, in notation_for(interval).
std::string format_outward(Interval interval, int decimals);

}  // namespace accel
