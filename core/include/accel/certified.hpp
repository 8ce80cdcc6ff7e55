// Certified bounds: the tightest outward-rounded enclosure of the lesson's
// bounds, bit-identical in native code and WebAssembly.
//
// Meaning. Every returned endpoint (torque, numerator, the four candidates
// N/J, the acceleration range, the worst error) encloses the exact real value
// for the inputs. A double input means that double exactly, so J_min is the
// real Jhat - rJ and tau the real Jhat a_des + Bhat v, not their rounded
// values. When `tightest` is set, each lower end is the largest double <= the
// exact value and each upper end the smallest double >= it. An exact value
// beyond DBL_MAX gives DBL_MAX on the inner side and an infinity on the outer.
//
// Method (round-to-nearest only, so no rounding modes are needed; details and
// the exactness argument in core/src/expansion.hpp):
//  - The numerator is N = T0 + W v + d, with T0 = tau, or Jhat a_des for the
//    nominal command, and W the coefficient of v: -B for a given torque,
//    Bhat - B for the nominal command. With half-widths B = Bhat + s rB, so W =
//    -s rB and Bhat cancels exactly, as it does in real arithmetic.
//  - Each endpoint (of T0, W v, N, J) is a short sum of products of input
//    doubles, held unevaluated. W v and Jhat a_des are bilinear, so their
//    extremes are at the four corners, picked by exact comparisons.
//  - Each candidate is [floor(N/J), ceil(N/J)] by an exact remainder test.
//    floor and ceil are monotone, so the least floor over the candidates is
//    the floor of the exact a_min (and likewise for a_max): the four-quotient
//    argument of bounds.hpp carries over with no rounding in between.
//  - The worst error max(a_max - a_des, a_des - a_min) is the largest of
//    ceil((N_max - a_des J)/J) and ceil((a_des J - N_min)/J) for J = J_min,
//    J_max: again exact quotients of product sums.
//  - Speed: a floating-point filter (core/src/filter.hpp, with its proof)
//    decides nearly every comparison and remainder sign from plain and
//    compensated double sums with rigorous error bounds, and the exact
//    expansions decide the rest. The filter answers only where the exact
//    path would, and then the same, so the results are the exact path's bit
//    for bit. Nothing allocates. A band evaluates the terms of W v, which do
//    not depend on the request, once, and each point exactly as
//    certified_bounds does.
//
// Range where `tightest` is guaranteed: every nonzero input, and every nonzero
// exact value that is rounded (torque, numerator and candidate endpoints, the
// worst error and its parts), has magnitude in [2^-490, 2^490]. Outside it a
// product sum may span more than the double range. A quotient that cannot be
// evaluated exactly is then enclosed by interval arithmetic (round to nearest,
// then one ulp outward, which encloses even under overflow and underflow),
// and if a comparison cannot be decided the whole bound is computed that way;
// `tightest` is then false and the result still encloses.
//
// Interval inputs (e.g. decimals, see decimal_text.hpp). Each parameter may be
// an interval of doubles containing its exact value; every returned endpoint
// then encloses its exact value for every choice of values in the intervals.
// Each endpoint of the box (J_min, N_max, ...) is carried with its least and
// greatest value over the intervals, all inputs varying independently (Jhat in
// the command and in J too); acceleration and numerator are then the tightest
// for that hull, so the only slack is the inputs' own width (one ulp for a
// decimal), amplified only where N or J cancels. The rules of parameters.hpp
// apply at the corners: all lower ends, all upper ends, and (half-widths) the
// widest box, Jhat and Bhat low with rJ, rB, D high. A rule monotone in each
// input thus holds for every value; an ordering (J_max >= J_min) broken only
// within one ulp gap goes unnoticed. A message shows the numbers as typed and
// the exact value they give; where they meet a rule that a corner breaks it
// says so ("J_min = Jhat - rJ = 1 - 0.9999999999999999 = 1e-16, but certified
// bounds must hold for the doubles next to the typed numbers too, which give
// J_min = Jhat - rJ = 1 - 1 = 0; J_min must be > 0").
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "accel/bounds.hpp"
#include "accel/parameters.hpp"
#include "accel/result.hpp"

namespace accel {

// A ParameterSet whose values are intervals of doubles, set by API key.
class IntervalParameterSet {
 public:
  IntervalParameterSet() = default;
  // Every given parameter as the point interval of its double.
  static IntervalParameterSet points(const ParameterSet& parameters);

  // False for an unknown key. value.lo <= value.hi is checked on use.
  bool set(std::string_view key, Interval value);
  bool set(std::string_view key, double value) { return set(key, Interval{value, value}); }
  // The tightest interval of doubles around the decimal text (decimal_text.hpp),
  // the text kept for messages; the error names the key.
  std::optional<InputError> set_decimal(std::string_view key, std::string_view text);

  // Every parameter at its lower (upper) end.
  [[nodiscard]] const ParameterSet& lower() const { return lower_; }
  [[nodiscard]] const ParameterSet& upper() const { return upper_; }
  // The decimal text each parameter was set from, by index in
  // parameter_names(); "" for one set as a double.
  [[nodiscard]] const std::array<std::string, 13>& typed_texts() const { return texts_; }

 private:
  ParameterSet lower_;
  ParameterSet upper_;
  std::array<std::string, 13> texts_;
};

// A candidate N/J as in bounds.hpp; the flags mean "may attain".
struct CertifiedCandidate {
  End numerator;
  End inertia;
  Interval acceleration;
  bool attains_min;
  bool attains_max;
};

// The two ends of a range, each enclosed on both sides (the least value in
// min, the greatest in max), so that a reader can be shown the digits of an
// end where its enclosure fixes them (format_enclosure in decimal_text.hpp).
struct EnclosedEnds {
  Interval min;
  Interval max;
};

// The model box's hull over the inputs, each end rounded outward, and each
// end on its own (J_min in inertia_ends.min, J_max in inertia_ends.max, ...).
struct CertifiedBox {
  Interval inertia;
  Interval damping;
  Interval disturbance;
  EnclosedEnds inertia_ends;
  EnclosedEnds damping_ends;
  EnclosedEnds disturbance_ends;
};

struct CertifiedBounds {
  CertifiedBox box;
  Interval torque;
  Interval numerator;
  EnclosedEnds numerator_ends;                   // N_min and N_max; numerator is their hull
  std::array<CertifiedCandidate, 4> candidates;  // same order as AccelerationBounds
  Interval acceleration;
  EnclosedEnds acceleration_ends;     // a_min and a_max; acceleration is their hull
  std::optional<double> worst_error;  // an upper bound, when a_des is given
  // [a lower bound, worst_error]: the worst error is at least the largest
  // attainable a_max less a_des, and a_des less the least attainable a_min.
  std::optional<Interval> worst_error_enclosure;
  bool tightest;  // every endpoint of the hulls is the tightest double
};

Result<CertifiedBounds> certified_bounds(const IntervalParameterSet& parameters);

// The band of sweep_band with certified a_min and a_max at each request (the
// parameters without aDes or torque; the sweep sets aDes). Since a_max is a
// maximum of functions linear in a_des it is convex, and a_min concave, so
// straight lines between the points still enclose the band in between. The
// requests, `nominal` and `selected` are those of the plain band at the
// parameters' lower ends (a model's line is a value, not a bound).
Result<Band> certified_sweep_band(const IntervalParameterSet& parameters, const SweepRange& range,
                                  const std::optional<JointModel>& selected = std::nullopt);

}  // namespace accel
