// The bound along a trajectory: the lesson's numbers, the single-sample bound
// at every sample bit for bit, and errors that name the sample.
#include "accel/trajectory.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "accel/parameters.hpp"
#include "fixtures.hpp"

namespace accel {
namespace {

using testing::parameters_from;
using testing::seed_fixture;
using testing::six_decimals;

const ModelFamily kLesson = family_from_half_widths({1.0, 0.2, 0.2, 0.1, 0.2}).value();

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

TEST(Trajectory, SeedCasesOfOneBoxAreTheLessonsNumbers) {
  // The fixture's nominal-command cases, one trajectory per box.
  struct Samples {
    ModelFamily family;
    std::vector<double> v, a_des;
    std::vector<nlohmann::json> expect;
  };
  std::map<std::string, Samples> by_box;
  for (const auto& entry : seed_fixture()["cases"]) {
    if (!entry.contains("expect") || !entry["params"].contains("aDes")) continue;
    nlohmann::json box = entry["params"];
    box.erase("v");
    box.erase("aDes");
    Samples& samples = by_box[box.dump()];
    samples.family = resolve_family(parameters_from(box)).value();
    samples.v.push_back(entry["params"]["v"]);
    samples.a_des.push_back(entry["params"]["aDes"]);
    samples.expect.push_back(entry["expect"]);
  }
  ASSERT_GE(by_box.size(), 3u);
  for (const auto& [box, samples] : by_box) {
    SCOPED_TRACE(box);
    const auto bounds = trajectory_bounds(samples.family, samples.v, samples.a_des);
    ASSERT_TRUE(bounds.ok()) << bounds.error();
    for (std::size_t i = 0; i < samples.v.size(); ++i) {
      const auto& expect = samples.expect[i];
      EXPECT_EQ(six_decimals(bounds.value().torque[i]), expect["torque"]);
      EXPECT_EQ(six_decimals(bounds.value().a_min[i]), expect["acceleration"][0]);
      EXPECT_EQ(six_decimals(bounds.value().a_max[i]), expect["acceleration"][1]);
      EXPECT_EQ(six_decimals(bounds.value().worst_error[i]), expect["worstError"]);
    }
  }
}

TEST(Trajectory, EverySampleIsTheSingleSampleBoundBitForBit) {
  std::mt19937_64 rng(8);
  const auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  for (int box = 0; box < 50; ++box) {
    const double j_hat = uniform(0.05, 5), b_hat = uniform(0, 2);
    const auto family = family_from_half_widths(
        {j_hat, b_hat, uniform(0, 0.9) * j_hat, uniform(0, 1) * b_hat, uniform(0, 2)});
    ASSERT_TRUE(family.ok()) << family.error();
    // Zero and both signs of v and a_des, the kinks included in between.
    std::vector<double> v{0, -0.0, 1, -1}, a_des{0, 1, -0.0, -1};
    for (int i = 0; i < 1000; ++i) {
      v.push_back(uniform(-5, 5));
      a_des.push_back(uniform(-5, 5));
    }
    const auto bounds = trajectory_bounds(family.value(), v, a_des);
    ASSERT_TRUE(bounds.ok()) << bounds.error();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto command = nominal_command(family.value(), v[i], a_des[i]).value();
      const auto single = acceleration_bounds(family.value(), command).value();
      ASSERT_EQ(bits(bounds.value().torque[i]), bits(single.torque)) << i;
      ASSERT_EQ(bits(bounds.value().a_min[i]), bits(single.acceleration.lo)) << i;
      ASSERT_EQ(bits(bounds.value().a_max[i]), bits(single.acceleration.hi)) << i;
      ASSERT_EQ(bits(bounds.value().worst_error[i]), bits(*single.worst_error)) << i;
    }
  }
}

TEST(Trajectory, AnEmptyTrajectoryHasNoSamples) {
  const auto bounds = trajectory_bounds(kLesson, {}, {});
  ASSERT_TRUE(bounds.ok()) << bounds.error();
  EXPECT_TRUE(bounds.value().torque.empty());
  EXPECT_TRUE(bounds.value().worst_error.empty());
}

InputError error_of(const std::vector<double>& v, const std::vector<double>& a_des) {
  const auto bounds = trajectory_bounds(kLesson, v, a_des);
  return bounds.ok() ? InputError{"no error"} : bounds.input_error();
}

void expect_error(const InputError& error, const std::string& message,
                  const std::vector<std::string>& keys) {
  EXPECT_EQ(error.text(), message);
  EXPECT_EQ(error.keys, keys) << message;
}

TEST(Trajectory, ErrorsNameTheFirstSampleWithoutABound) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::string beyond = " is beyond the largest number this lab can hold (about 1.8e308)";
  expect_error(error_of({1, 2, 3}, {1, 2}), "v and a_des must have the same length, got 3 and 2",
               {"v", "aDes"});
  expect_error(error_of({1, 1, nan, inf}, {1, 1, 1, 1}), "sample 2: v must be a number, got nan",
               {"v"});
  expect_error(error_of({1, 1}, {0, -inf}), "sample 1: a_des" + beyond, {"aDes"});
  expect_error(error_of({1, 1e308}, {1, std::numeric_limits<double>::max()}),
               "sample 1: tau = Jhat*a_des + Bhat*v = 1.7976931348623157e+308 + 2e+307" + beyond,
               {"jHat", "aDes", "bHat", "v"});
  // tau and N are finite, N_max / J_min = 1.5e308 / 0.8 is not.
  expect_error(error_of({1, 1, 1}, {1, 1, 1.5e308}),
               "sample 2: a_max = N_max/J_min = 1.5e+308/0.8" + beyond,
               {"jHat", "aDes", "rB", "v", "dMax", "rJ"});
}

}  // namespace
}  // namespace accel
