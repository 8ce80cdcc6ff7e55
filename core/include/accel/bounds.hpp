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
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "accel/result.hpp"

namespace accel {

struct Interval {
  double lo;
  double hi;
};

// The stated family of allowed models plus the nominal estimate the command uses.
struct ModelFamily {
  double j_hat;  // nominal inertia Jhat, kg m^2
  double b_hat;  // nominal damping Bhat, N m s/rad
  Interval inertia;
  Interval damping;
  Interval disturbance;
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

Result<ModelFamily> family_from_half_widths(const HalfWidths& widths);
// The box given as explicit ranges, as in the lesson's Python example.
Result<ModelFamily> family_from_ranges(const ModelFamily& ranges);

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

struct AccelerationBounds {
  double torque;
  Interval numerator;
  std::array<Candidate, 4> candidates;  // (N_min,J_min) (N_min,J_max) (N_max,J_min) (N_max,J_max)
  Interval acceleration;
  std::optional<double> worst_error;  // max |a - a_des| over the box, when a_des is known
};

Result<AccelerationBounds> acceleration_bounds(const ModelFamily& family, const Command& command);

// The hot path behind acceleration_bounds, the sweep and the trajectory,
// without validation: the caller guarantees a validated family and finite
// inputs. Inline, so that a loop over samples in any file compiles to plain
// arithmetic rather than four calls a sample.
inline double nominal_torque(const ModelFamily& family, double velocity, double a_des) {
  return family.j_hat * a_des + family.b_hat * velocity;
}

inline Interval numerator_range(const ModelFamily& family, double torque, double velocity) {
  const double with_b_min = -family.damping.lo * velocity;
  const double with_b_max = -family.damping.hi * velocity;
  return {torque + std::min(with_b_min, with_b_max) + family.disturbance.lo,
          torque + std::max(with_b_min, with_b_max) + family.disturbance.hi};
}

inline Interval acceleration_range(const ModelFamily& family, Interval numerator) {
  // Rounding is monotone, so the floating-point minimum of the four
  // quotients is the one the real-arithmetic argument picks by sign. Picking
  // the divisor, not the quotient, leaves no branch: loops over it vectorize.
  const Interval j = family.inertia;
  return {numerator.lo / (numerator.lo >= 0 ? j.hi : j.lo),
          numerator.hi / (numerator.hi >= 0 ? j.lo : j.hi)};
}

// max |a - a_des| over the acceleration range.
inline double worst_error(Interval acceleration, double a_des) {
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

// What a band holds besides its ends, which certified_sweep_band shares: the
// requests, the nominal line and the selected model's line, after the checks
// of v, the range and the model, and of the selected line (a value, which
// must be a finite double to be drawn). a_min and a_max are left empty.
std::optional<InputError> band_lines(const ModelFamily& family, double velocity,
                                     const SweepRange& range,
                                     const std::optional<JointModel>& selected, Band& band);

}  // namespace accel
