// Decimal numbers in and out of certified mode, decided exactly.
//
// A user who types 0.2 means the real number 0.2, which no double equals.
// decimal_interval gives the tightest interval of doubles containing it (a
// point when it is a double), to pass to IntervalParameterSet::set. The
// formatters print a double rounded outward at a fixed number of decimals, so
// a printed certified interval still contains the truth. Both compare against
// the exact decimal expansion of a double (every double has a finite one),
// never against printf's or strtod's rounding.
#pragma once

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

// value rounded down (toward -inf) or up (toward +inf) to `decimals` digits
// after the point, in fixed notation ("-0.583334"; "inf" for an infinity).
std::string format_down(double value, int decimals);
std::string format_up(double value, int decimals);
// "[lo, hi]" with lo rounded down and hi rounded up.
std::string format_outward(Interval interval, int decimals);

}  // namespace accel
