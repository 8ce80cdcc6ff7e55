#include "fixtures.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace accel::testing {

std::string fixture_path(const std::string& name) {
  return std::string(ACCEL_FIXTURES_DIR) + "/" + name;
}

const nlohmann::json& seed_fixture() {
  static const nlohmann::json fixture = [] {
    std::ifstream in(fixture_path("seed_cases.json"));
    if (!in) throw std::runtime_error("cannot open seed_cases.json");
    return nlohmann::json::parse(in);
  }();
  return fixture;
}

ParameterSet parameters_from(const nlohmann::json& params) {
  ParameterSet parameters;
  for (const auto& [key, value] : params.items()) {
    const auto field = parameter_field(key);
    if (!field) throw std::runtime_error("fixture has an unknown parameter " + key);
    parameters.*field = value.get<double>();
  }
  return parameters;
}

const nlohmann::json& beyond_box_fixture() {
  static const nlohmann::json fixture = [] {
    std::ifstream in(fixture_path("beyond_box_cases.json"));
    if (!in) throw std::runtime_error("cannot open beyond_box_cases.json");
    return nlohmann::json::parse(in);
  }();
  return fixture;
}

BeyondBoxParameters beyond_box_parameters_from(const nlohmann::json& params) {
  BeyondBoxParameters parameters;
  for (const auto& [key, value] : params.items()) {
    const BeyondBoxName* name = beyond_box_name(key);
    if (!name) throw std::runtime_error("fixture has an unknown parameter " + key);
    parameters.*name->field = value.get<double>();
  }
  return parameters;
}

BoxPosition position_from(const nlohmann::json& p) {
  return {p.at("sJ").get<double>(), p.at("sB").get<double>(), p.at("sD").get<double>()};
}

JointModel model_from(const nlohmann::json& m) {
  return {m.at("j").get<double>(), m.at("b").get<double>(), m.at("d").get<double>()};
}

std::string six_decimals(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", value == 0 ? 0.0 : value);
  return buffer;
}

}  // namespace accel::testing
