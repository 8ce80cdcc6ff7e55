// Named parameters as a caller supplies them (a CLI line, a JS object), and
// the rules that turn them into a validated family and command.
//
// The keys are the API's names (jHat, rJ, aDes, ...); messages use the
// lesson's symbols (Jhat, rJ, a_des, ...). Every front end maps its input to
// a ParameterSet through parameter_names(), so all of them accept the same
// keys and report the same errors.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "accel/bounds.hpp"

namespace accel {

struct ParameterSet {
  std::optional<double> j_hat, b_hat;
  std::optional<double> r_j, r_b, d_max;                    // the half-width form
  std::optional<double> j_min, j_max, b_min, b_max, d_min;  // explicit ranges
  std::optional<double> velocity;
  std::optional<double> a_des, torque;  // exactly one of them
};

struct ParameterName {
  std::string_view key;
  std::optional<double> ParameterSet::*field;
};

const std::array<ParameterName, 13>& parameter_names();
// The field for a key, or nullptr for an unknown key.
std::optional<double> ParameterSet::*parameter_field(std::string_view key);

struct Case {
  ModelFamily family;
  Command command;
};

// Rules: jHat, bHat and v are required; the inertia box is rJ or jMin with
// jMax, likewise for damping; the disturbance is dMax (d in [-dMax, dMax]) or
// dMin with dMax; exactly one of aDes and torque.
Result<ModelFamily> resolve_family(const ParameterSet& parameters);
Result<Case> resolve_case(const ParameterSet& parameters);

}  // namespace accel
