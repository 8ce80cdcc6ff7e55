// The band as the joint's speed varies at a fixed request: at each v the
// nominal command tau = Jhat a_des + Bhat v and the bound of bounds.hpp, bit
// for bit. In v the numerator ends are piecewise linear,
//   N_min(v) = Jhat a_des - D + (Bhat - B_max) v  for v >= 0, (Bhat - B_min) v for v < 0,
//   N_max(v) = Jhat a_des + D + (Bhat - B_min) v  for v >= 0, (Bhat - B_max) v for v < 0,
// with a kink at v = 0, where the damping term's extreme switches ends; and
// a_min, a_max divide them by J_max or J_min by their sign, so they kink
// again where N_min or N_max crosses zero. The sweep holds all of these
// points, so straight lines between its points draw the band exactly. The
// damping error (Bhat - B) v vanishes at v = 0: with rJ = D = 0 the band
// closes there.
#pragma once

#include <optional>
#include <vector>

#include "accel/bounds.hpp"
#include "accel/certified.hpp"
#include "accel/result.hpp"

namespace accel {

struct VelocityBand {
  std::vector<double> v;
  std::vector<double> a_min;
  std::vector<double> a_max;
  std::vector<double> nominal;   // the nominal prediction, a = a_des at every v
  std::vector<double> selected;  // the selected model's acceleration, if one was given
};

// range.from and range.to are velocities ("v from", "v to" in messages,
// keys from and to); the family must be validated.
Result<VelocityBand> sweep_velocity_band(const ModelFamily& family, double a_des,
                                         const SweepRange& range,
                                         const std::optional<JointModel>& selected = std::nullopt);

// The same band with certified ends at each speed (certified_bounds with v
// set to it; the parameters' own v is ignored). Every a(v) of one model is
// linear in v, so a_max, their maximum, is convex and a_min concave: straight
// lines between the certified points still enclose the band in between. The
// speeds and the lines are those of the plain band at the parameters' lower
// ends (a model's line is a value, not a bound).
Result<VelocityBand> certified_velocity_band(
    const IntervalParameterSet& parameters, const SweepRange& range,
    const std::optional<JointModel>& selected = std::nullopt);

// The velocities in (from, to) where the band kinks: 0 and the zero
// crossings of N_min and N_max, in increasing order.
std::vector<double> velocity_kinks(const ModelFamily& family, double a_des, double from, double to);

}  // namespace accel
