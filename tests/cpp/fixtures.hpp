// The shared seed fixture (tests/fixtures/seed_cases.json) for the C++ tests.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "accel/bounds.hpp"
#include "accel/parameters.hpp"

namespace accel::testing {

const nlohmann::json& seed_fixture();
std::string fixture_path(const std::string& name);

ParameterSet parameters_from(const nlohmann::json& params);
BoxPosition position_from(const nlohmann::json& position);
JointModel model_from(const nlohmann::json& model);

// The lesson's display: six decimals, with -0 shown as 0.
std::string six_decimals(double value);

}  // namespace accel::testing
