// The shared seed fixture (tests/fixtures/seed_cases.json) for the C++ tests.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "accel/beyond_box.hpp"
#include "accel/bounds.hpp"
#include "accel/parameters.hpp"

namespace accel::testing {

const nlohmann::json& seed_fixture();
std::string fixture_path(const std::string& name);

ParameterSet parameters_from(const nlohmann::json& params);
// Beyond the box: its fixture (beyond_box_cases.json), and a case's params by the 20 keys.
const nlohmann::json& beyond_box_fixture();
BeyondBoxParameters beyond_box_parameters_from(const nlohmann::json& params);
BoxPosition position_from(const nlohmann::json& position);
JointModel model_from(const nlohmann::json& model);

// The lesson's display: six decimals, with -0 shown as 0.
std::string six_decimals(double value);

}  // namespace accel::testing
