#include "seed_example.hpp"

#include <cstdio>

#include "accel/bounds.hpp"

namespace accel::cli {
namespace {

template <typename... Args>
std::string formatted(const char* format, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

}  // namespace

std::string seed_example_output() {
  // Jhat, Bhat, velocity = 1.0, 0.2, 1.0; the box as explicit ranges.
  const double velocity = 1.0;
  const ModelFamily family =
      family_from_ranges({1.0, 0.2, {0.8, 1.2}, {0.1, 0.3}, {-0.2, 0.2}}).value();
  const JointModel selected{1.1, 0.25, -0.1};
  const JointModel outside_box{0.1, family.b_hat, 0};

  std::string out;
  for (const double desired : {1.0, -1.0, 0.0}) {
    const Command command = nominal_command(family, velocity, desired).value();
    const AccelerationBounds bounds = acceleration_bounds(family, command).value();
    const ModelResponse actual = model_response(family, command, selected).value();
    out += formatted("desired=%+.1f, torque=%+.6f, range=[%+.6f, %+.6f]\n", desired, bounds.torque,
                     bounds.acceleration.lo, bounds.acceleration.hi);
    out += formatted("selected=%+.6f, error=%+.6f, worst=%.6f\n", actual.acceleration,
                     *actual.error, *bounds.worst_error);
  }
  const Command command = nominal_command(family, velocity, 1.0).value();
  const ModelResponse outside = model_response(family, command, outside_box).value();
  out += formatted("outside-box inertia 0.1: acceleration=%.6f\n", outside.acceleration);
  return out;
}

}  // namespace accel::cli
