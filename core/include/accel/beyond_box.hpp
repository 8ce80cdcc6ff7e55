// Beyond the seed's box: velocity measurement error, Coulomb friction with
// sticking, and ranges of every form (docs/beyond-box.md).
//
// The model. For a true speed v != 0 the joint obeys
//   J a = tau - B v - F sgn(v) + d,
// and at v = 0 it sticks while friction can hold it: with Q = tau + d,
//   a = sgn(Q) max(|Q| - F, 0) / J   (static friction equal to F).
// J in [J_min, J_max] (J_min > 0), B in [B_min, B_max] (B_min >= 0), d in
// [d_min, d_max], F in [F_min, F_max] (0 <= F_min). The command is
//   tau = Jhat a_des + Bhat v_c + Fhat sgn(v_c),   sgn(0) = 0,
// with v_c the speed the controller measures, or a given torque. With E >= 0
// the measurement error, either v is given (the true speed) and v_c ranges
// over [v - E, v + E], or vMeasured is given (v_c = v_m) and the true speed
// ranges over [v_m - E, v_m + E].
//
// The reported set is the closure of the accelerations over every allowed
// combination, as its disjoint closed pieces in increasing order, with their
// hull and the worst |a - a_des| over it.
//
// Why it is a union of at most nine intervals, each spanned by corners.
// Split the ranges of v and v_c each into their parts v < 0, v = 0, v > 0
// (those that meet the range), and take the closure of each part. In a sign
// case (one part of v, one of v_c) the signs s = sgn(v), s_c = sgn(v_c) are
// fixed, and every term of
//   N = Jhat a_des + Bhat v_c + Fhat s_c - B v - F s + d
// is a product of at most two variables that enter no other term (Jhat and
// Bhat of the command are numbers, not the model's J and B), so N's least and
// greatest values over the case's closed box are sums of each term's least and
// greatest, each at a corner of its own two variables. Per sign case:
//  - s = +1 or -1 (moving): a = N/J with J > 0 independent of N. For fixed J,
//    a is increasing in N; for fixed N it is monotone in J (decreasing for
//    N >= 0, increasing for N < 0). So the least a is N_min/J_max if N_min >= 0,
//    else N_min/J_min; the greatest N_max/J_min if N_max >= 0, else N_max/J_max:
//    the four-quotient argument of bounds.hpp with this case's numerator.
//  - v = 0 (sticking): a = g(Q, F)/J with g(Q, F) = sgn(Q) max(|Q| - F, 0).
//    g is continuous and nondecreasing in Q; in F it is nonincreasing for
//    Q > 0 and nondecreasing for Q < 0. So the least g is max(Q_min - F_max, 0)
//    if Q_min > 0, else min(Q_min + F_min, 0); the greatest max(Q_max - F_min, 0)
//    if Q_max >= 0, else min(Q_max + F_max, 0); each is then divided by J as
//    above by its sign.
// In each case the map is continuous on the case's closed box (connected) and
// monotone in each variable with the others fixed, so its least and greatest
// values are at corners (move one variable at a time to the end that does not
// increase it) and, by connectedness, its image is the whole closed interval
// between them: every value inside is attained (in the closure, for a part
// v_c > 0 whose end 0 is a limit). The set is the union of the cases'
// intervals; sorted by their lower ends, an interval that starts at or before
// the end of the pieces so far (touching included) joins the last piece.
//
// Range forms. Each of J and B is given by a half-width (rJ: J in
// [Jhat - rJ, Jhat + rJ]), a percentage (pctJ: J in Jhat (1 -+ pctJ/100)) or
// its ends (jMin, jMax) with Jhat inside; each parameter may take its own
// form, and two forms for one parameter are an error naming both keys. The
// disturbance is dMax alone (d in [-dMax, dMax], today's half-width D) or
// dMin with dMax, where dMax is then the upper end d_max (as today's ranges).
//
// Plain and certified. beyond_box_bounds evaluates these ends in round to
// nearest, and merges pieces by comparing the rounded ends.
// certified_beyond_box_bounds evaluates every end exactly (every quantity is a
// finite sum of products of input doubles, scaled by 100 so that a percentage's
// end Jhat (100 -+ p)/100 is exact too, held as an expansion built with
// expansion.hpp's error-free TwoSum and TwoProduct), decides every case split,
// corner and merge by exact signs, and rounds each piece's end outward to the
// tightest double. Inputs given as intervals (decimal text) vary
// independently over their intervals, Jhat and Bhat of the command apart from
// the box's, as certified.hpp's hull does; the ends are then the tightest for
// that hull. A product outside expansion.hpp's window (magnitudes in
// [2^-900, 2^900]) cannot be held exactly and is reported as an input error.
//
// Today's path. With no new key given, or each at its default (fcMin, fcMax,
// fcHat, vErr 0; v rather than vMeasured, or vMeasured with vErr 0, read as
// v) and the box in one of today's forms, both functions return today's
// acceleration_bounds or certified_bounds bit for bit, with pieces the one
// interval.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "accel/bounds.hpp"
#include "accel/parameters.hpp"
#include "accel/result.hpp"

namespace accel {

// Today's parameters and the new ones.
struct BeyondBoxParameters : ParameterSet {
  std::optional<double> pct_j, pct_b;    // percentage forms of J's and B's ranges
  std::optional<double> fc_min, fc_max;  // the Coulomb level F's range, default [0, 0]
  std::optional<double> fc_hat;          // the level the command compensates, default 0
  std::optional<double> v_err;           // E, default 0
  std::optional<double> v_measured;      // the reading, instead of v
};

struct BeyondBoxName {
  std::string_view key;
  std::optional<double> BeyondBoxParameters::*field;
  bool beyond_box;  // one of the new keys
};

// The one key table: parameter_names() in its order, then pctJ, pctB, fcMin,
// fcMax, fcHat, vErr, vMeasured.
inline constexpr std::size_t kBeyondBoxNames = 20;
const std::array<BeyondBoxName, kBeyondBoxNames>& beyond_box_names();
// The entry for a key, or nullptr for an unknown key.
const BeyondBoxName* beyond_box_name(std::string_view key);
// Whether any of the new keys is given.
bool has_beyond_box_key(const BeyondBoxParameters& parameters);

struct BeyondBoxBounds {
  // The command at the nominal speed: at v_c = v, or at v_m (a given torque as given).
  double torque;
  // The command's range over the measurement error (v given, vErr > 0, aDes given).
  std::optional<Interval> torque_range;
  Interval acceleration;         // the hull of the pieces
  std::vector<Interval> pieces;  // disjoint, closed, in increasing order
  std::optional<double> worst_error;
};

Result<BeyondBoxBounds> beyond_box_bounds(const BeyondBoxParameters& parameters);

// Beyond-box parameters as intervals of doubles, by key (like IntervalParameterSet).
class IntervalBeyondBoxParameters {
 public:
  IntervalBeyondBoxParameters() = default;
  static IntervalBeyondBoxParameters points(const BeyondBoxParameters& parameters);
  // False for an unknown key.
  bool set(std::string_view key, Interval value);
  bool set(std::string_view key, double value) { return set(key, Interval{value, value}); }
  // The tightest interval of doubles around the decimal text; the error names the key.
  std::optional<InputError> set_decimal(std::string_view key, std::string_view text);
  [[nodiscard]] const BeyondBoxParameters& lower() const { return lower_; }
  [[nodiscard]] const BeyondBoxParameters& upper() const { return upper_; }

 private:
  BeyondBoxParameters lower_;
  BeyondBoxParameters upper_;
};

struct CertifiedBeyondBoxBounds {
  Interval torque;
  std::optional<Interval> torque_range;
  Interval acceleration;
  std::vector<Interval> pieces;       // each end the tightest double outward
  std::optional<double> worst_error;  // an upper bound
  bool tightest;
};

Result<CertifiedBeyondBoxBounds> certified_beyond_box_bounds(
    const IntervalBeyondBoxParameters& parameters);

// The set over evenly spaced requests (request_grid: the same points as
// sweep_band's grid, without its kinks). Point i's pieces are
// [piece_ends[2k], piece_ends[2k + 1]] for k in [piece_offsets[i],
// piece_offsets[i + 1]); a_min and a_max are the hulls.
struct BeyondBoxBand {
  std::vector<double> a_des;
  std::vector<double> a_min;
  std::vector<double> a_max;
  std::vector<std::uint32_t> piece_offsets;  // a_des.size() + 1 entries
  std::vector<double> piece_ends;
};

// The parameters without aDes or torque; the sweep sets aDes.
Result<BeyondBoxBand> beyond_box_sweep(const BeyondBoxParameters& parameters,
                                       const SweepRange& range);
Result<BeyondBoxBand> certified_beyond_box_sweep(const IntervalBeyondBoxParameters& parameters,
                                                 const SweepRange& range);

}  // namespace accel
