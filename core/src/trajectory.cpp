#include "accel/trajectory.hpp"

#include <cmath>
#include <string>

namespace accel {
namespace {

// The outputs are fresh vectors, so no two arrays overlap. Saying so with
// __restrict lets Clang (the WebAssembly build) vectorize a loop over six
// arrays, which it declines otherwise for the overlap checks it would need.
void bound_samples(const ModelFamily& family, std::size_t n, const double* __restrict velocity,
                   const double* __restrict a_des, double* __restrict torque,
                   double* __restrict a_min, double* __restrict a_max, double* __restrict worst) {
  for (std::size_t i = 0; i < n; ++i) {
    torque[i] = nominal_torque(family, velocity[i], a_des[i]);
    const NominalBound b = nominal_bound(family, velocity[i], a_des[i]);
    a_min[i] = b.acceleration.lo;
    a_max[i] = b.acceleration.hi;
    worst[i] = b.worst_error;
  }
}

// The rules and messages are those of one sample through nominal_command and
// acceleration_bounds, said of that sample.
InputError sample_error(const ModelFamily& family, double velocity, double a_des,
                        std::size_t index) {
  const auto command = nominal_command(family, velocity, a_des);
  const InputError error = command.ok() ? acceleration_bounds(family, command.value()).input_error()
                                        : command.input_error();
  return {"sample " + std::to_string(index) + ": " + error.marked, error.keys};
}

}  // namespace

Result<TrajectoryBounds> trajectory_bounds(const ModelFamily& family,
                                           std::span<const double> velocity,
                                           std::span<const double> a_des) {
  if (velocity.size() != a_des.size()) {
    std::string message = "v and a_des must have the same length, got ";
    message.append(std::to_string(velocity.size()))
        .append(" and ")
        .append(std::to_string(a_des.size()));
    return InputError{message, {"v", "aDes"}};
  }
  const std::size_t n = velocity.size();
  TrajectoryBounds out;
  out.torque.resize(n);
  out.a_min.resize(n);
  out.a_max.resize(n);
  out.worst_error.resize(n);
  bound_samples(family, n, velocity.data(), a_des.data(), out.torque.data(), out.a_min.data(),
                out.a_max.data(), out.worst_error.data());
  // A sample fails the single-sample checks exactly when one of its results
  // is not finite: a non-finite v or a_des, or a step beyond the doubles,
  // carries through to them (J is finite and > 0). Checking afterwards keeps
  // the loop branch-free.
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(out.worst_error[i])) {  // as acceleration_bounds does
      out.worst_error[i] = direct_worst_error({out.a_min[i], out.a_max[i]}, a_des[i]);
    }
    if (!std::isfinite(out.torque[i]) || !std::isfinite(out.a_min[i]) ||
        !std::isfinite(out.a_max[i]) || !std::isfinite(out.worst_error[i])) {
      return sample_error(family, velocity[i], a_des[i], i);
    }
  }
  return out;
}

}  // namespace accel
