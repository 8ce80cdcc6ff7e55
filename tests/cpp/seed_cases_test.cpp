// Every number of the lesson, from the shared fixture, through the C++ core.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "accel/bounds.hpp"
#include "accel/number_text.hpp"
#include "accel/parameters.hpp"
#include "fixtures.hpp"

namespace accel {
namespace {

using testing::parameters_from;
using testing::seed_fixture;
using testing::six_decimals;

Case resolved(const nlohmann::json& params) {
  const auto c = resolve_case(parameters_from(params));
  EXPECT_TRUE(c.ok()) << c.error();
  return c.value();
}

End end_named(const std::string& name) { return name == "min" ? End::min : End::max; }

bool has_candidate(const AccelerationBounds& bounds, const nlohmann::json& tag, bool for_min) {
  for (const Candidate& c : bounds.candidates) {
    if (c.numerator == end_named(tag[0]) && c.inertia == end_named(tag[1]) &&
        (for_min ? c.attains_min : c.attains_max)) {
      return true;
    }
  }
  return false;
}

void expect_interval(Interval value, const nlohmann::json& expected) {
  EXPECT_EQ(six_decimals(value.lo), expected[0].get<std::string>());
  EXPECT_EQ(six_decimals(value.hi), expected[1].get<std::string>());
}

TEST(SeedCases, BoundsMatchTheLesson) {
  for (const auto& entry : seed_fixture()["cases"]) {
    if (!entry.contains("expect")) continue;
    SCOPED_TRACE(entry["name"].get<std::string>());
    const Case c = resolved(entry["params"]);
    const auto bounds = acceleration_bounds(c.family, c.command);
    ASSERT_TRUE(bounds.ok()) << bounds.error();
    const auto& expect = entry["expect"];
    EXPECT_EQ(six_decimals(bounds.value().torque), expect["torque"].get<std::string>());
    expect_interval(bounds.value().numerator, expect["numerator"]);
    expect_interval(bounds.value().acceleration, expect["acceleration"]);
    if (expect.contains("worstError")) {
      ASSERT_TRUE(bounds.value().worst_error.has_value());
      EXPECT_EQ(six_decimals(*bounds.value().worst_error), expect["worstError"].get<std::string>());
    } else {
      EXPECT_FALSE(bounds.value().worst_error.has_value());
    }
    if (expect.contains("attainsMin")) {
      EXPECT_TRUE(has_candidate(bounds.value(), expect["attainsMin"], true));
      EXPECT_TRUE(has_candidate(bounds.value(), expect["attainsMax"], false));
    }
  }
}

TEST(SeedCases, SelectedModelsMatchTheLesson) {
  for (const auto& entry : seed_fixture()["cases"]) {
    if (!entry.contains("selected")) continue;
    SCOPED_TRACE(entry["name"].get<std::string>());
    const Case c = resolved(entry["params"]);
    const auto& selected = entry["selected"];
    const auto& expect = selected["expect"];
    JointModel model{};
    if (selected.contains("position")) {
      const auto& position = seed_fixture()["positions"][selected["position"].get<std::string>()];
      const auto at = model_at(c.family, testing::position_from(position));
      ASSERT_TRUE(at.ok()) << at.error();
      model = at.value();
      EXPECT_EQ(six_decimals(model.inertia), expect["j"].get<std::string>());
      EXPECT_EQ(six_decimals(model.damping), expect["b"].get<std::string>());
      EXPECT_EQ(six_decimals(model.disturbance), expect["d"].get<std::string>());
    } else {
      model = testing::model_from(selected["model"]);
    }
    const auto response = model_response(c.family, c.command, model);
    ASSERT_TRUE(response.ok()) << response.error();
    EXPECT_EQ(six_decimals(response.value().acceleration),
              expect["acceleration"].get<std::string>());
    EXPECT_EQ(six_decimals(*response.value().error), expect["error"].get<std::string>());
    EXPECT_EQ(response.value().inside_box.all(), expect["insideBox"].get<bool>());
  }
}

TEST(SeedCases, ThePresetsGiveTheLessonsRanges) {
  for (const auto& preset : seed_fixture()["presets"]) {
    SCOPED_TRACE(preset["name"].get<std::string>());
    nlohmann::json params = seed_fixture()["defaults"];
    params.update(preset["set"]);
    const Case c = resolved(params);
    const auto bounds = acceleration_bounds(c.family, c.command).value();
    expect_interval(bounds.acceleration, preset["expect"]["acceleration"]);
    EXPECT_EQ(six_decimals(*bounds.worst_error), preset["expect"]["worstError"].get<std::string>());
  }
}

// The message in both notations and the keys of the parameters it concerns,
// as the fixture has them.
template <class T>
void expect_error(const Result<T>& result, const nlohmann::json& entry) {
  ASSERT_FALSE(result.ok()) << entry["message"];
  EXPECT_EQ(result.error(), entry["message"].get<std::string>());
  EXPECT_EQ(result.input_error().text(Symbols::lesson), entry["lessonMessage"].get<std::string>());
  EXPECT_EQ(result.input_error().keys, entry["keys"].get<std::vector<std::string>>())
      << entry["message"];
}

TEST(SeedCases, InvalidParametersNameTheRuleTheyBreak) {
  for (const auto& entry : seed_fixture()["errors"]) {
    expect_error(resolve_case(parameters_from(entry["params"])), entry);
  }
}

TEST(SeedCases, InvalidSweepsPositionsAndModelsAreRejected) {
  const Case c = resolved(seed_fixture()["defaults"]);
  for (const auto& entry : seed_fixture()["sweepErrors"]) {
    const auto& s = entry["sweep"];
    expect_error(
        sweep_band(c.family, c.command.velocity,
                   {s["from"].get<double>(), s["to"].get<double>(), s["points"].get<int>()}),
        entry);
  }
  for (const auto& entry : seed_fixture()["positionErrors"]) {
    expect_error(model_at(c.family, testing::position_from(entry["position"])), entry);
  }
  for (const auto& entry : seed_fixture()["modelErrors"]) {
    expect_error(model_response(c.family, c.command, testing::model_from(entry["model"])), entry);
  }
}

using Keys = std::vector<std::string>;

template <class T>
void expect_error(const Result<T>& result, const std::string& message, const Keys& keys) {
  ASSERT_FALSE(result.ok()) << message;
  EXPECT_EQ(result.error(), message);
  EXPECT_EQ(result.input_error().keys, keys) << message;
}

TEST(Validation, NonFiniteInputsAreNamed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::string beyond = " is beyond the largest number this lab can hold (about 1.8e308)";
  expect_error(family_from_half_widths({nan, 0.2, 0.2, 0.1, 0.2}), "Jhat must be a number, got nan",
               {"jHat"});
  expect_error(family_from_half_widths({1, 0.2, 0.2, 0.1, inf}), "D" + beyond, {"dMax"});
  expect_error(family_from_half_widths({1.5e308, 0.2, 0.9e308, 0.1, 0.2}),
               "J_max = Jhat + rJ = 1.5e+308 + 9e+307" + beyond, {"jHat", "rJ"});
  const ModelFamily family = family_from_half_widths({1, 0.2, 0.2, 0.1, 0.2}).value();
  expect_error(nominal_command(family, -inf, 1), "v" + beyond, {"v"});
  expect_error(applied_torque(1, nan), "tau must be a number, got nan", {"torque"});
  expect_error(model_response(family, nominal_command(family, 1, 1).value(), {1, -0.5, 0}),
               "actual B = -0.5 must be >= 0", {"b"});
  expect_error(model_at(family, {0, nan, 0}), "sB = nan must be in [-1, 1]", {"sB"});
}

TEST(Validation, ExplicitRangesFollowTheSameRules) {
  expect_error(family_from_ranges({1, 0.2, {0, 1}, {0.1, 0.3}, {-0.2, 0.2}}),
               "J_min = 0 must be > 0", {"jMin"});
  expect_error(family_from_ranges({1, 0.2, {0.8, 1.2}, {-0.1, 0.3}, {-0.2, 0.2}}),
               "B_min = -0.1 must be >= 0", {"bMin"});
  expect_error(family_from_ranges({1, 0.2, {0.8, 1.2}, {0.1, 0.3}, {0.2, -0.2}}),
               "d_max = -0.2 must be >= d_min = 0.2", {"dMax", "dMin"});
  ParameterSet mixed = parameters_from(seed_fixture()["defaults"]);
  mixed.j_min = 0.8;
  expect_error(resolve_case(mixed),
               "give the box either as half-widths (rJ, rB, dMax) or as ranges "
               "(jMin, jMax, bMin, bMax, dMin, dMax), not both",
               {"rJ", "rB", "jMin"});
}

TEST(Validation, MessagesShowTheTypedNumbersAndTheValueTheyGive) {
  // The doubles' own difference would print as -0.19999999999999996.
  ParameterSet p = parameters_from(seed_fixture()["defaults"]);
  p.r_j = 1.2;
  expect_error(resolve_case(p), "J_min = Jhat - rJ = 1 - 1.2 = -0.2 must be > 0", {"jHat", "rJ"});
  p.r_j = 0.2;
  p.b_hat = 0.1;
  p.r_b = 0.30000000000000004;
  expect_error(resolve_case(p),
               "B_min = Bhat - rB = 0.1 - 0.30000000000000004 = -0.20000000000000004 must be >= 0",
               {"bHat", "rB"});
}

TEST(Validation, OneErrorReadsInBothNotations) {
  // The CLI and the JS API spell the symbols in ASCII, the page as the lesson
  // does; both come from the one marked message.
  ParameterSet p = parameters_from(seed_fixture()["defaults"]);
  p.r_j = 1.2;
  const InputError j_min = resolve_case(p).input_error();
  EXPECT_EQ(j_min.text(Symbols::lesson), "J_min = Ĵ − r_J = 1 − 1.2 = −0.2 must be > 0");
  EXPECT_EQ(j_min.text(), "J_min = Jhat - rJ = 1 - 1.2 = -0.2 must be > 0");
  p.r_j = 0.2;
  p.j_hat = 1e308;
  p.a_des = 10;
  const InputError torque = resolve_case(p).input_error();
  EXPECT_EQ(torque.text(Symbols::lesson),
            "Ĵ·a_des = 1e+308·10 is beyond the largest number this lab can hold (about 1.8e308)");
  EXPECT_EQ(torque.keys, (std::vector<std::string>{"jHat", "aDes"}));
  // A message with nothing to spell reads the same in both.
  p.velocity = std::nullopt;
  EXPECT_EQ(resolve_case(p).input_error().text(Symbols::lesson), "missing parameter v");
}

TEST(Validation, BrokenRulesAreNamedInOneOrder) {
  // Presence, then each parameter finite in key order, then the box, then the command.
  ParameterSet p = parameters_from(seed_fixture()["defaults"]);
  p.r_j = -1;
  p.d_max = -1;
  p.velocity = std::numeric_limits<double>::infinity();
  expect_error(resolve_case(p), "v is beyond the largest number this lab can hold (about 1.8e308)",
               {"v"});
  p.velocity = 1;
  expect_error(resolve_case(p), "rJ = -1 must be >= 0", {"rJ"});
  p.r_j = 0.2;
  expect_error(resolve_case(p), "D = -1 must be >= 0", {"dMax"});
  p.a_des.reset();
  expect_error(resolve_case(p), "missing parameter aDes (or torque)", {"aDes", "torque"});
}

TEST(Validation, EveryQuantityBeyondTheDoublesIsRefusedByItsFirstStep) {
  const std::string beyond = " is beyond the largest number this lab can hold (about 1.8e308)";
  const auto bounds_of = [](const nlohmann::json& params) {
    const auto c = resolve_case(parameters_from(params));
    return c.ok() ? acceleration_bounds(c.value().family, c.value().command)
                  : Result<AccelerationBounds>(c.input_error());
  };
  // With half-widths rB |v| <= Bhat |v|, which the command has checked already.
  const nlohmann::json half_widths = {{"jHat", 1},     {"bHat", 1},     {"rJ", 0.5}, {"rB", 1},
                                      {"dMax", 1e308}, {"v", -1.5e308}, {"aDes", 1}};
  expect_error(bounds_of(half_widths),
               "N_min = Jhat*a_des - rB*|v| - D = 1 - 1.5e+308 - 1e+308" + beyond,
               {"jHat", "aDes", "rB", "v", "dMax"});
  const nlohmann::json damping = {{"jHat", 1}, {"bHat", 0},     {"jMin", 0.5}, {"jMax", 1},
                                  {"bMin", 0}, {"bMax", 1e300}, {"dMin", 0},   {"dMax", 0},
                                  {"v", 1e10}, {"aDes", 1}};
  expect_error(bounds_of(damping), "(Bhat - B_max)*v = -1e+300*1e+10" + beyond,
               {"bHat", "bMax", "v"});
  const nlohmann::json ranges = {{"jHat", 1}, {"bHat", 0},    {"jMin", 1e-300}, {"jMax", 1},
                                 {"bMin", 0}, {"bMax", 0},    {"dMin", 0},      {"dMax", 0},
                                 {"v", 1},    {"aDes", 1e300}};
  expect_error(bounds_of(ranges), "a_max = N_max/J_min = 1e+300/1e-300" + beyond,
               {"jHat", "aDes", "bHat", "bMin", "v", "dMax", "jMin"});
  // Issue 18's case: every end is finite but the worst error was 1e999.
  const nlohmann::json worst = {{"jHat", 1e-10}, {"bHat", 0},    {"jMin", 1},        {"jMax", 1},
                                {"bMin", 0},     {"bMax", 0},    {"dMin", -1.5e308}, {"dMax", 0},
                                {"v", 0},        {"aDes", 1e308}};
  expect_error(bounds_of(worst),
               "worst error = |a_min - a_des| = |-1.4999999999e+308 - 1e+308|" + beyond,
               {"jHat", "aDes", "bHat", "bMax", "v", "dMin", "jMin"});
}

TEST(Sweep, HoldsTheKinksAndAgreesWithThePointBounds) {
  // Default box, v = 1: N_min = a + 0.2 - 0.3 - 0.2 is zero at a = 0.3 and
  // N_max = a + 0.2 - 0.1 + 0.2 at a = -0.3.
  const Case c = resolved(seed_fixture()["defaults"]);
  const auto band = sweep_band(c.family, 1.0, {-2, 2, 5}, JointModel{1.1, 0.25, -0.1});
  ASSERT_TRUE(band.ok()) << band.error();
  const Band& b = band.value();
  ASSERT_EQ(b.a_des.size(), 7u);
  EXPECT_NEAR(b.a_des[2], -0.3, 1e-15);
  EXPECT_NEAR(b.a_des[4], 0.3, 1e-15);
  for (std::size_t i = 0; i < b.a_des.size(); ++i) {
    const auto point =
        acceleration_bounds(c.family, nominal_command(c.family, 1.0, b.a_des[i]).value());
    EXPECT_EQ(b.a_min[i], point.value().acceleration.lo);
    EXPECT_EQ(b.a_max[i], point.value().acceleration.hi);
    EXPECT_EQ(b.nominal[i], b.a_des[i]);
    EXPECT_NEAR(b.selected[i], (b.a_des[i] * 1 + 0.2 - 0.25 - 0.1) / 1.1, 1e-15);
  }
  EXPECT_EQ(b.a_des.front(), -2);
  EXPECT_EQ(b.a_des.back(), 2);
}

// The double strtod reads for hundredths / 100 written as a decimal ("-1.86").
double hundredths(int n) {
  char text[16];
  std::snprintf(text, sizeof text, "%s%d.%02d", n < 0 ? "-" : "", std::abs(n) / 100,
                std::abs(n) % 100);
  return std::strtod(text, nullptr);
}

TEST(Sweep, EachRequestIsTheDoubleNearestToItsDecimal) {
  // The page's sweep, -2 to 2 in steps of 0.02: -1.86, not -1.8599999999999999.
  // Both kinks (a_des = -0.3, 0.3) are grid points, so they appear once each.
  const ModelFamily f = family_from_half_widths({1, 0.2, 0.2, 0.1, 0.2}).value();
  const auto band = sweep_band(f, 1.0, {-2, 2, 201});
  ASSERT_TRUE(band.ok()) << band.error();
  const std::vector<double>& a = band.value().a_des;
  ASSERT_EQ(a.size(), 201u);
  for (int i = 0; i < 201; ++i) EXPECT_EQ(a[i], hundredths(-200 + 2 * i)) << i;
  EXPECT_EQ(shortest_text(a[7]), "-1.86");
  EXPECT_EQ(std::count(a.begin(), a.end(), -0.3), 1);
  EXPECT_EQ(std::count(a.begin(), a.end(), 0.3), 1);
  // At the kinks one end of the band is zero, up to the rounding of the request.
  EXPECT_NEAR(band.value().a_max[85], 0, 1e-15);
  EXPECT_NEAR(band.value().a_min[115], 0, 1e-15);
  // Endpoints that are no doubles: 0.1 to 0.7 in steps of 0.1.
  const auto tenths = sweep_band(f, -2.0, {0.1, 0.7, 7});
  ASSERT_TRUE(tenths.ok()) << tenths.error();
  EXPECT_EQ(tenths.value().a_des, (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}));
}

TEST(Sweep, ABandBeyondTheDoublesIsNamedBeforeTheSelectedLine) {
  // Both leave the doubles at a_des = -2; the cause is Jhat*a_des, which the
  // message names with its keys, not the model's acceleration.
  const ModelFamily f = family_from_half_widths({1e308, 0.2, 0.2, 0.1, 0.2}).value();
  const JointModel model = model_at(f, {0.5, 0.5, -0.5}).value();
  const auto band = sweep_band(f, 1.0, {-2, 2, 201}, model);
  ASSERT_FALSE(band.ok());
  EXPECT_EQ(band.input_error().text(Symbols::lesson),
            "the band at a_des = −2: Ĵ·a_des = 1e+308·(−2) is beyond the largest number this lab "
            "can hold (about 1.8e308)");
  EXPECT_EQ(band.input_error().keys, (std::vector<std::string>{"jHat", "from", "to"}));
}

TEST(Sweep, AKinkOffTheGridIsAddedAtItsPlace) {
  // Steps of 0.5 from -1.3: -0.3 is a grid point, the kink near 0.3 is not.
  // N_min = a - 0.1 - 0.2 is zero at the exact 0.1 + 0.2 of the doubles, which
  // lies halfway between 0.3 and 0.30000000000000004: the kink is the shorter.
  const ModelFamily f = family_from_half_widths({1, 0.2, 0.2, 0.1, 0.2}).value();
  const auto band = sweep_band(f, 1.0, {-1.3, 2.7, 9});
  ASSERT_TRUE(band.ok()) << band.error();
  EXPECT_EQ(band.value().a_des,
            (std::vector<double>{-1.3, -0.8, -0.3, 0.2, 0.3, 0.7, 1.2, 1.7, 2.2, 2.7}));
}

TEST(Sweep, EndpointsWrittenWithManyDigitsStillGiveAnOrderedGrid) {
  // Found by the fuzzer: 1.2345678901234568e20 prints as 123456789012345680000,
  // 21 digits, more than an int64 holds; the grid falls back to the step.
  const ModelFamily f = family_from_half_widths({1, 0.2, 0.2, 0.1, 0.2}).value();
  const auto band = sweep_band(f, 1.0, {-1.2345678901234568e20, 1.2345678901234568e20, 3});
  ASSERT_TRUE(band.ok()) << band.error();
  EXPECT_EQ(band.value().a_des,
            (std::vector<double>{-1.2345678901234568e20, -0.3, 0.0, 0.3, 1.2345678901234568e20}));
}

TEST(Sweep, StaysOrderedWhenTheStepRoundsUp) {
  // Found by the fuzzer: among subnormals the rounded step overshoots, and the
  // grid must still end at "to" and increase.
  const ModelFamily f = family_from_half_widths({1, 0.2, 0.2, 0.1, 0.2}).value();
  const auto band = sweep_band(f, 1.0, {7.86e-322, 9.5e-322, 38});
  ASSERT_TRUE(band.ok()) << band.error();
  const std::vector<double>& a = band.value().a_des;
  EXPECT_EQ(a.back(), 9.5e-322);
  for (std::size_t i = 1; i < a.size(); ++i) EXPECT_LT(a[i - 1], a[i]);
}

}  // namespace
}  // namespace accel
