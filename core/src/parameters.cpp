#include "accel/parameters.hpp"

#include <string>

#include "messages.hpp"
#include "validation.hpp"

namespace accel {
namespace {

using Field = std::optional<double> ParameterSet::*;

std::optional<InputError> require(const ParameterSet& p, Field field, std::string_view key) {
  if (p.*field) return std::nullopt;
  return InputError{"missing parameter " + std::string(key), {std::string(key)}};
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

// Stage 1 for the box (validation.hpp).
std::optional<InputError> box_given(const ParameterSet& p) {
  if (auto missing = require_all(p, "jHat", "bHat")) return missing;
  if (!has_explicit_ranges(p)) return require_all(p, "rJ", "rB", "dMax");
  if (p.r_j || p.r_b) {
    InputError mixed{
        "give the box either as half-widths (rJ, rB, dMax) or as ranges "
        "(jMin, jMax, bMin, bMax, dMin, dMax), not both",
        {}};
    for (const char* key : {"rJ", "rB", "jMin", "jMax", "bMin", "bMax", "dMin"}) {
      if (p.*parameter_field(key)) mixed.keys.emplace_back(key);
    }
    return mixed;
  }
  return require_all(p, "jMin", "jMax", "bMin", "bMax", "dMin", "dMax");
}

// The box's parameters alone, for validation::family.
ParameterSet box_of(const ParameterSet& p) {
  ParameterSet box = p;
  box.velocity.reset();
  box.a_des.reset();
  box.torque.reset();
  return box;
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

namespace validation {

Result<ModelFamily> resolve_family(const messages::Inputs& in) {
  if (auto missing = box_given(in.values())) return *missing;
  return family(messages::Inputs(box_of(in.values()), in.typed()));
}

Result<Case> resolve_case(const messages::Inputs& in) {
  const ParameterSet& p = in.values();
  if (auto missing = box_given(p)) return *missing;
  if (auto missing = require_all(p, "v")) return *missing;
  if (p.a_des && p.torque)
    return InputError{"give either aDes or torque, not both", {"aDes", "torque"}};
  if (!p.a_des && !p.torque) {
    return InputError{"missing parameter aDes (or torque)", {"aDes", "torque"}};
  }
  if (auto broken = finite_inputs(in)) return *broken;
  const auto f = family(messages::Inputs(box_of(p), in.typed()));
  if (!f.ok()) return f.input_error();
  const auto c = command(in, f.value());
  if (!c.ok()) return c.input_error();
  return Case{f.value(), c.value()};
}

}  // namespace validation

Result<ModelFamily> resolve_family(const ParameterSet& parameters) {
  return validation::resolve_family(messages::Inputs(parameters));
}

Result<Case> resolve_case(const ParameterSet& parameters) {
  return validation::resolve_case(messages::Inputs(parameters));
}

}  // namespace accel
