#include "accel/parameters.hpp"

#include <string>

namespace accel {
namespace {

using Field = std::optional<double> ParameterSet::*;

std::optional<InputError> require(const ParameterSet& p, Field field, std::string_view key) {
  if (p.*field) return std::nullopt;
  return InputError{"missing parameter " + std::string(key)};
}

template <typename... Keys>
std::optional<InputError> require_all(const ParameterSet& p, Keys... keys) {
  std::optional<InputError> missing;
  ((missing = missing ? missing : require(p, parameter_field(keys), keys)), ...);
  return missing;
}

bool has_explicit_ranges(const ParameterSet& p) {
  return p.j_min || p.j_max || p.b_min || p.b_max || p.d_min;
}

}  // namespace

const std::array<ParameterName, 13>& parameter_names() {
  static const std::array<ParameterName, 13> names{{
      {"jHat", &ParameterSet::j_hat},
      {"bHat", &ParameterSet::b_hat},
      {"rJ", &ParameterSet::r_j},
      {"rB", &ParameterSet::r_b},
      {"dMax", &ParameterSet::d_max},
      {"jMin", &ParameterSet::j_min},
      {"jMax", &ParameterSet::j_max},
      {"bMin", &ParameterSet::b_min},
      {"bMax", &ParameterSet::b_max},
      {"dMin", &ParameterSet::d_min},
      {"v", &ParameterSet::velocity},
      {"aDes", &ParameterSet::a_des},
      {"torque", &ParameterSet::torque},
  }};
  return names;
}

std::optional<double> ParameterSet::*parameter_field(std::string_view key) {
  for (const auto& name : parameter_names()) {
    if (name.key == key) return name.field;
  }
  return nullptr;
}

Result<ModelFamily> resolve_family(const ParameterSet& p) {
  if (auto missing = require_all(p, "jHat", "bHat")) return *missing;
  if (!has_explicit_ranges(p)) {
    if (auto missing = require_all(p, "rJ", "rB", "dMax")) return *missing;
    return family_from_half_widths({*p.j_hat, *p.b_hat, *p.r_j, *p.r_b, *p.d_max});
  }
  if (p.r_j || p.r_b) {
    return InputError{
        "give the box either as half-widths (rJ, rB, dMax) or as ranges "
        "(jMin, jMax, bMin, bMax, dMin, dMax), not both"};
  }
  if (auto missing = require_all(p, "jMin", "jMax", "bMin", "bMax", "dMin", "dMax")) {
    return *missing;
  }
  return family_from_ranges(
      {*p.j_hat, *p.b_hat, {*p.j_min, *p.j_max}, {*p.b_min, *p.b_max}, {*p.d_min, *p.d_max}});
}

Result<Case> resolve_case(const ParameterSet& p) {
  const auto family = resolve_family(p);
  if (!family.ok()) return InputError{family.error()};
  if (auto missing = require_all(p, "v")) return *missing;
  if (p.a_des && p.torque) return InputError{"give either aDes or torque, not both"};
  if (!p.a_des && !p.torque) return InputError{"missing parameter aDes (or torque)"};
  const auto command = p.a_des ? nominal_command(family.value(), *p.velocity, *p.a_des)
                               : applied_torque(*p.velocity, *p.torque);
  if (!command.ok()) return InputError{command.error()};
  return Case{family.value(), command.value()};
}

}  // namespace accel
