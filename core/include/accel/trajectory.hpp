// The bound along a trajectory: the nominal command at every sample (v, a_des)
// of one model family, in one call.
#pragma once

#include <span>
#include <vector>

#include "accel/bounds.hpp"
#include "accel/result.hpp"

namespace accel {

// Sample i's torque, acceleration range and worst error, exactly (bit for bit)
// those of acceleration_bounds for nominal_command(family, v[i], a_des[i]).
struct TrajectoryBounds {
  std::vector<double> torque;
  std::vector<double> a_min;
  std::vector<double> a_max;
  std::vector<double> worst_error;
};

// The family must be validated (family_from_half_widths, resolve_family, ...).
// A sample without a bound fails the whole call with the single-sample
// message, said of that sample: "sample 17: v must be a number, got nan".
Result<TrajectoryBounds> trajectory_bounds(const ModelFamily& family,
                                           std::span<const double> velocity,
                                           std::span<const double> a_des);

}  // namespace accel
