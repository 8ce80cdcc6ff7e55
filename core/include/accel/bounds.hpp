// The acceleration bound of a horizontal rigid joint under model uncertainty.
//
//   J a = tau - B v + d,   J in [J_min, J_max] (J_min > 0), B in [B_min, B_max]
//   (B_min >= 0), d in [d_min, d_max], velocity v known exactly.
//
// For a fixed torque the numerator N = tau - B v + d ranges over
// [N_min, N_max]; N/J is monotone in N for J > 0 and monotone in J for a
// fixed N, so the extrema of a over the box are among the four quotients
// N_min/J_min, N_min/J_max, N_max/J_min, N_max/J_max. Every candidate is
// attained by a model in the box, so the interval is tight in real arithmetic.
// Here it is evaluated in round-to-nearest floating point.
//
// The numerator in the lesson's error form. Under the nominal command
// tau = Jhat a_des + Bhat v the numerator is
//   N = Jhat a_des + (Bhat - B) v + d,
// evaluated as T0 + (W v + d) with T0 = Jhat a_des and W = Bhat - B at the
// end that makes W v least (N_min) or greatest (N_max). With half-widths
// W = -+rB exactly, so Bhat v never enters: a large Bhat v cannot swamp a
// small request (Jhat 0.5, Bhat 50, v 10, a_des 0.001 gives N = 0.0005, not
// 500.0005 - 500). With explicit ranges W = Bhat - B_min or Bhat - B_max is
// rounded once. For a given torque there is no request to separate, and
// T0 = tau, W = -B. The worst error is read off the same form,
//   a - a_des = ((Jhat - J) a_des + (Bhat - B) v + d) / J,
// at the J each end of the range divides by, with Jhat - J = -+rJ exactly for
// half-widths: its error is relative to its own terms, not to a_des.
//
// Accuracy. Let u = 2^-53, eta = 2^-1074 (the smallest subnormal), and for
// an end of the range (N_min, a_min or N_max, a_max)
//   S = |T0| + |W v| + |d|
// with that end's W and d (for half-widths S = |Jhat a_des| + rB |v| + D at
// both ends). Then, against the exact real values for the doubles given
// (J_min the real Jhat - rJ, and so on):
//   |N computed - N| <= 5u S + 2 eta,
//   |a computed - a| <= (8u S + 3 eta) / J_min + 2 eta       (also each
//                        candidate with that N),
//   |worst computed - worst| <= (16u E + 4 eta) / J_min + 2 eta,
//                        E = max over both ends of |Jhat - J| |a_des| + |W v| + |d|,
// with |Jhat - J| the larger of |Jhat - J_min|, |Jhat - J_max| (rJ for
// half-widths). Why: each term of N meets at most four roundings (a product,
// W itself or B = Bhat +- rB, and two sums), so |N computed - N| <=
// (4u + O(u^2)) S plus eta/2 for each product that underflows; the quotient
// adds its own rounding and that of J_min = Jhat - rJ, 2u |N|. An end takes
// J_min or J_max by the sign of the computed N; where that sign is wrong,
// |N| is below the error of N, so both quotients are that close to zero, and
// dividing by J_min covers it. For the worst error the terms are those of
// its own numerator, (Jhat - J) a_des + W v + d, but a J taken by a wrong sign
// moves it by up to |N computed - N| / J_min, and where that happens N is so
// small that S <= 2E + eta: hence the factor 16. The constants cover the
// O(u^2) terms and the rounding of computing the bounds themselves, which
// acceleration_bounds does (Accuracy below). Relative to the result itself
// the bound is large only where the terms cancel: N much smaller than S, or
// the worst error much smaller than E.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "accel/result.hpp"

namespace accel {

struct Interval {
  double lo;
  double hi;
};

enum class BoxForm { half_widths, ranges };

// The stated family of allowed models plus the nominal estimate the command uses.
struct ModelFamily {
  double j_hat;  // nominal inertia Jhat, kg m^2
  double b_hat;  // nominal damping Bhat, N m s/rad
  Interval inertia;
  Interval damping;
  Interval disturbance;
  // Jhat - J and Bhat - B over the box, [Jhat - J_max, Jhat - J_min] and
  // [Bhat - B_max, Bhat - B_min]: [-rJ, rJ] and [-rB, rB] exactly for
  // half-widths, each end rounded once for ranges.
  Interval inertia_mismatch;
  Interval damping_mismatch;
  BoxForm form;
};

// The lesson's form of the box: J in [Jhat - rJ, Jhat + rJ],
// B in [Bhat - rB, Bhat + rB], d in [-D, D].
struct HalfWidths {
  double j_hat;
  double b_hat;
  double r_j;
  double r_b;
  double d_max;
};

// The box given as explicit ranges, as in the lesson's Python example.
struct BoxRanges {
  double j_hat;
  double b_hat;
  Interval inertia;
  Interval damping;
  Interval disturbance;
};

Result<ModelFamily> family_from_half_widths(const HalfWidths& widths);
Result<ModelFamily> family_from_ranges(const BoxRanges& ranges);

// The state and the torque applied at it. a_des is present when the torque is
// the nominal command tau = Jhat a_des + Bhat v.
struct Command {
  double velocity;
  double torque;
  std::optional<double> a_des;
};

Result<Command> nominal_command(const ModelFamily& family, double velocity, double a_des);
Result<Command> applied_torque(double velocity, double torque);

enum class End { min, max };

// One of the four endpoint quotients N/J.
struct Candidate {
  End numerator;
  End inertia;
  double acceleration;
  bool attains_min;
  bool attains_max;
};

// How far a plain result may be from the exact one (see Accuracy above), for
// the min end (N_min, a_min and the candidates with N_min) and the max end.
struct EndErrors {
  double at_min;
  double at_max;
};

struct Accuracy {
  EndErrors numerator;
  EndErrors acceleration;
  std::optional<double> worst_error;
};

struct AccelerationBounds {
  double torque;
  Interval numerator;
  std::array<Candidate, 4> candidates;  // (N_min,J_min) (N_min,J_max) (N_max,J_min) (N_max,J_max)
  Interval acceleration;
  std::optional<double> worst_error;  // max |a - a_des| over the box, when a_des is known
  Accuracy accuracy;
};

Result<AccelerationBounds> acceleration_bounds(const ModelFamily& family, const Command& command);

// The hot path behind acceleration_bounds, the sweep and the trajectory,
// without validation: the caller guarantees a validated family and finite
// inputs. Inline, so that a loop over samples in any file compiles to plain
// arithmetic rather than calls a sample, and without branches, so that it
// vectorizes.
inline double nominal_torque(const ModelFamily& family, double velocity, double a_des) {
  return family.j_hat * a_des + family.b_hat * velocity;
}

// W v + d at N_min and at N_max, for W over w and d over the disturbance.
inline Interval error_terms(Interval w, Interval disturbance, double velocity) {
  const double with_w_lo = w.lo * velocity;
  const double with_w_hi = w.hi * velocity;
  return {std::min(with_w_lo, with_w_hi) + disturbance.lo,
          std::max(with_w_lo, with_w_hi) + disturbance.hi};
}

// Those of the nominal command, W = Bhat - B; they do not depend on a_des.
inline Interval nominal_error_terms(const ModelFamily& family, double velocity) {
  return error_terms(family.damping_mismatch, family.disturbance, velocity);
}

// N = T0 + (W v + d) at both ends.
inline Interval numerator_range(double t0, Interval error_terms) {
  return {t0 + error_terms.lo, t0 + error_terms.hi};
}

inline Interval nominal_numerator_range(const ModelFamily& family, double velocity, double a_des) {
  return numerator_range(family.j_hat * a_des, nominal_error_terms(family, velocity));
}

inline Interval acceleration_range(const ModelFamily& family, Interval numerator) {
  // Rounding is monotone, so the floating-point minimum of the four
  // quotients is the one the real-arithmetic argument picks by sign. Picking
  // the divisor, not the quotient, leaves no branch: loops over it vectorize.
  const Interval j = family.inertia;
  const double j_below = numerator.lo >= 0 ? j.hi : j.lo;
  const double j_above = numerator.hi >= 0 ? j.lo : j.hi;
  return {numerator.lo / j_below, numerator.hi / j_above};
}

// Everything a nominal request's bound reports, from one body: split into
// functions that each choose J again, GCC no longer vectorizes the loop.
struct NominalBound {
  Interval error_terms;  // W v + d at N_min and N_max
  Interval numerator;
  Interval acceleration;
  // max |a - a_des| over the box: max(|a_min - a_des|, |a_max - a_des|), each
  // ((Jhat - J) a_des + W v + d)/J at the J its end of the range takes.
  // Not finite where (Jhat - J) a_des alone is beyond the doubles though
  // a - a_des need not be (J_max far above Jhat and a huge request): then
  // direct_worst_error stands in, outside the loops, which it would slow.
  double worst_error;
};

inline NominalBound nominal_bound(const ModelFamily& family, double velocity, double a_des) {
  NominalBound b;
  b.error_terms = nominal_error_terms(family, velocity);
  b.numerator = numerator_range(family.j_hat * a_des, b.error_terms);
  const Interval j = family.inertia;
  const Interval m = family.inertia_mismatch;  // Jhat - J_max, Jhat - J_min
  const bool lo_positive = b.numerator.lo >= 0;
  const bool hi_positive = b.numerator.hi >= 0;
  const double j_below = lo_positive ? j.hi : j.lo;
  const double m_below = lo_positive ? m.lo : m.hi;
  const double j_above = hi_positive ? j.lo : j.hi;
  const double m_above = hi_positive ? m.hi : m.lo;
  b.acceleration = {b.numerator.lo / j_below, b.numerator.hi / j_above};
  const double below = (m_below * a_des + b.error_terms.lo) / j_below;
  const double above = (m_above * a_des + b.error_terms.hi) / j_above;
  b.worst_error = std::max(std::abs(below), std::abs(above));
  return b;
}

// The worst error from the range's own ends, where the error form overflowed.
inline double direct_worst_error(Interval acceleration, double a_des) {
  return std::max(std::abs(acceleration.lo - a_des), std::abs(acceleration.hi - a_des));
}

// One particular model, e.g. the "actual" joint.
struct JointModel {
  double inertia;
  double damping;
  double disturbance;
};

struct BoxMembership {
  bool inertia;
  bool damping;
  bool disturbance;
  [[nodiscard]] bool all() const { return inertia && damping && disturbance; }
};

struct ModelResponse {
  double acceleration;
  std::optional<double> error;  // a - a_des, when a_des is known
  BoxMembership inside_box;     // outside means the bound's assumptions do not apply
};

Result<ModelResponse> model_response(const ModelFamily& family, const Command& command,
                                     const JointModel& model);

// A model's acceleration under the nominal command, in the error form:
// (Jhat a_des + ((Bhat - B) v + d)) / J.
inline double model_acceleration(const ModelFamily& family, const JointModel& model,
                                 double velocity, double a_des) {
  return (family.j_hat * a_des + ((family.b_hat - model.damping) * velocity + model.disturbance)) /
         model.inertia;
}

// A fixed relative position in the box, each coordinate in [-1, 1]:
// -1 is the lower end, 0 the centre, +1 the upper end of that range.
struct BoxPosition {
  double inertia;
  double damping;
  double disturbance;
};

Result<JointModel> model_at(const ModelFamily& family, const BoxPosition& position);

struct SweepRange {
  double from;
  double to;
  int points;
};

// A sweep has from 2 to kMaxSweepPoints evenly spaced points.
inline constexpr int kMaxSweepPoints = 10'000'000;
// A count given as a double (a JS number) as the int a SweepRange holds: the
// same rules as sweep_band's, and "must be an integer" for a fraction, NaN or
// an infinity.
Result<int> sweep_points(double points);

// The band over requested accelerations at a fixed velocity. Besides the
// evenly spaced points it holds the requests where N_min or N_max is zero:
// a_min and a_max are piecewise linear with kinks only there, so straight
// lines between the points draw the band exactly.
struct Band {
  std::vector<double> a_des;
  std::vector<double> a_min;
  std::vector<double> a_max;
  std::vector<double> nominal;   // the nominal prediction, a = a_des
  std::vector<double> selected;  // the selected model's acceleration, if one was given
};

Result<Band> sweep_band(const ModelFamily& family, double velocity, const SweepRange& range,
                        const std::optional<JointModel>& selected = std::nullopt);

// The room sweep_band_into needs, in doubles: range.points + 2 requests (the
// kinks add at most two) for each of a_des, a_min, a_max and, with a selected
// model, selected. range.points as sweep_points gives it.
std::size_t band_room(const SweepRange& range, bool with_selected);

// sweep_band's band written into out (band_room doubles, left as they are
// beyond what is written): with n the band's length, which it returns, a_des
// at out, a_min at out + n, a_max at out + 2n and the selected model's line at
// out + 3n. The nominal line is a_des itself and is not written; nothing is
// zero-filled first, and each value is checked in the loop that computes it.
Result<std::size_t> sweep_band_into(const ModelFamily& family, double velocity,
                                    const SweepRange& range,
                                    const std::optional<JointModel>& selected, double* out);

// What a band holds besides its ends, which certified_sweep_band shares: the
// requests, the nominal line and the selected model's line, after the checks
// of v, the range and the model, and of the selected line (a value, which
// must be a finite double to be drawn). a_min and a_max are left empty.
std::optional<InputError> band_lines(const ModelFamily& family, double velocity,
                                     const SweepRange& range,
                                     const std::optional<JointModel>& selected, Band& band);
// The selected model's line over band.a_des (band_lines does this when given
// the model), refused where it leaves the doubles.
std::optional<InputError> selected_line(const ModelFamily& family, double velocity,
                                        const JointModel& model, Band& band);

}  // namespace accel
