// Properties of the bound over many random boxes: containment of every model
// in the box, tightness (each endpoint is a corner's acceleration), sign
// handling for both velocity signs and numerators that cross zero, and a
// sweep whose straight lines are the exact band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "accel/bounds.hpp"

namespace accel {
namespace {

struct RandomCase {
  ModelFamily family;
  Command command;
};

class RandomBoxes {
 public:
  explicit RandomBoxes(unsigned seed) : rng_(seed) {}

  RandomCase next() {
    const double j_hat = uniform(0.05, 10);
    const double b_hat = uniform(0, 3);
    // Degenerate widths (point boxes) a fifth of the time each.
    const double r_j = maybe_zero(uniform(0, 0.95) * j_hat);
    const double r_b = maybe_zero(uniform(0, 1) * b_hat);
    const double d_max = maybe_zero(uniform(0, 3));
    const ModelFamily family = family_from_half_widths({j_hat, b_hat, r_j, r_b, d_max}).value();
    const double v = maybe_zero(uniform(-5, 5));
    // Half of the requests sit near a kink, where a numerator crosses zero.
    const double numerator_offset =
        (coin() ? -b_hat * v + d_max + r_b * std::abs(v) : -b_hat * v - d_max - r_b * std::abs(v));
    const double a_des = coin() ? uniform(-5, 5) : numerator_offset / j_hat + uniform(-1e-3, 1e-3);
    return {family, nominal_command(family, v, a_des).value()};
  }

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  bool coin() { return std::bernoulli_distribution(0.5)(rng_); }

 private:
  double maybe_zero(double x) { return std::bernoulli_distribution(0.2)(rng_) ? 0 : x; }
  std::mt19937_64 rng_;
};

double acceleration_of(const Command& c, double j, double b, double d) {
  return (c.torque - b * c.velocity + d) / j;
}

// Floating-point slack for comparing differently rounded evaluations.
double slack(const RandomCase& rc) {
  const double scale = std::abs(rc.command.torque) +
                       rc.family.damping.hi * std::abs(rc.command.velocity) +
                       rc.family.disturbance.hi;
  return 1e-13 * scale / rc.family.inertia.lo + 1e-300;
}

// Runs check(case, its bounds, the generator) on count random cases.
template <typename Check>
void for_random_cases(unsigned seed, int count, Check check) {
  RandomBoxes boxes(seed);
  for (int trial = 0; trial < count; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const RandomCase rc = boxes.next();
    check(rc, acceleration_bounds(rc.family, rc.command).value(), boxes);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(Properties, EveryModelInTheBoxLiesInsideTheInterval) {
  for_random_cases(20261212, 2000,
                   [](const RandomCase& rc, const AccelerationBounds& bounds, RandomBoxes& boxes) {
                     const ModelFamily& f = rc.family;
                     const double eps = slack(rc);
                     const auto inside = [&](Interval range) {
                       return std::min(range.hi,
                                       boxes.uniform(range.lo, std::nextafter(range.hi, INFINITY)));
                     };
                     for (int i = 0; i < 200; ++i) {
                       const double value = acceleration_of(
                           rc.command, inside(f.inertia), inside(f.damping), inside(f.disturbance));
                       ASSERT_GE(value, bounds.acceleration.lo - eps);
                       ASSERT_LE(value, bounds.acceleration.hi + eps);
                     }
                   });
}

TEST(Properties, EachEndpointIsAttainedByACornerOfTheBox) {
  for_random_cases(7, 20000, [](const RandomCase& rc, const AccelerationBounds& bounds, auto&) {
    const ModelFamily& f = rc.family;
    double corner_min = INFINITY;
    double corner_max = -INFINITY;
    for (const double j : {f.inertia.lo, f.inertia.hi}) {
      for (const double b : {f.damping.lo, f.damping.hi}) {
        for (const double d : {f.disturbance.lo, f.disturbance.hi}) {
          const double value = acceleration_of(rc.command, j, b, d);
          corner_min = std::min(corner_min, value);
          corner_max = std::max(corner_max, value);
        }
      }
    }
    ASSERT_NEAR(bounds.acceleration.lo, corner_min, slack(rc));
    ASSERT_NEAR(bounds.acceleration.hi, corner_max, slack(rc));
  });
}

TEST(Properties, TheIntervalIsTheExtremeOfTheFourCandidates) {
  for_random_cases(11, 20000, [](const RandomCase& rc, const AccelerationBounds& bounds, auto&) {
    double lo = INFINITY;
    double hi = -INFINITY;
    bool min_marked = false;
    bool max_marked = false;
    for (const Candidate& c : bounds.candidates) {
      lo = std::min(lo, c.acceleration);
      hi = std::max(hi, c.acceleration);
      min_marked |= c.attains_min;
      max_marked |= c.attains_max;
    }
    ASSERT_EQ(bounds.acceleration.lo, lo);
    ASSERT_EQ(bounds.acceleration.hi, hi);
    ASSERT_TRUE(min_marked && max_marked);
    ASSERT_LE(bounds.numerator.lo, bounds.numerator.hi);
    // The worst error comes from the error form, a_min - a_des from the
    // rounded a_min: both within their error bounds of the same exact value.
    const double a_des = *rc.command.a_des;
    const double direct = std::max(std::abs(lo - a_des), std::abs(hi - a_des));
    const Accuracy& e = bounds.accuracy;
    ASSERT_LE(
        std::abs(*bounds.worst_error - direct),
        *e.worst_error + std::max(e.acceleration.at_min, e.acceleration.at_max) + 0x1p-52 * direct);
  });
}

TEST(Properties, ANegativeNumeratorTakesTheSmallInertiaForTheMinimum) {
  for_random_cases(13, 20000, [](const RandomCase& rc, const AccelerationBounds& bounds, auto&) {
    const Interval n = bounds.numerator;
    const Interval j = rc.family.inertia;
    ASSERT_EQ(bounds.acceleration.lo, n.lo < 0 ? n.lo / j.lo : n.lo / j.hi);
    ASSERT_EQ(bounds.acceleration.hi, n.hi < 0 ? n.hi / j.hi : n.hi / j.lo);
  });
}

TEST(Properties, StraightLinesBetweenSweepPointsAreTheExactBand) {
  int trial = 0;
  for_random_cases(17, 300, [&](const RandomCase& rc, const AccelerationBounds&, auto&) {
    const double v = rc.command.velocity;
    const auto band = sweep_band(rc.family, v, {-4, 4, 2 + trial++ % 9});
    ASSERT_TRUE(band.ok()) << band.error();
    const Band& b = band.value();
    ASSERT_TRUE(std::is_sorted(b.a_des.begin(), b.a_des.end()));
    for (std::size_t i = 0; i + 1 < b.a_des.size(); ++i) {
      for (const double t : {0.25, 0.5, 0.75}) {
        const double a = b.a_des[i] + t * (b.a_des[i + 1] - b.a_des[i]);
        const Interval exact =
            acceleration_bounds(rc.family, nominal_command(rc.family, v, a).value())
                .value()
                .acceleration;
        const double eps = 1e-12 * (1 + std::abs(exact.lo) + std::abs(exact.hi));
        ASSERT_NEAR(b.a_min[i] + t * (b.a_min[i + 1] - b.a_min[i]), exact.lo, eps);
        ASSERT_NEAR(b.a_max[i] + t * (b.a_max[i + 1] - b.a_max[i]), exact.hi, eps);
      }
    }
  });
}

TEST(Properties, AnInteriorPositionGivesAModelInsideTheBox) {
  for_random_cases(
      19, 5000, [](const RandomCase& rc, const AccelerationBounds& bounds, RandomBoxes& boxes) {
        const BoxPosition position{boxes.uniform(-1, 1), boxes.uniform(-1, 1),
                                   boxes.uniform(-1, 1)};
        const JointModel model = model_at(rc.family, position).value();
        const ModelResponse response = model_response(rc.family, rc.command, model).value();
        ASSERT_TRUE(response.inside_box.all());
        ASSERT_GE(response.acceleration, bounds.acceleration.lo - slack(rc));
        ASSERT_LE(response.acceleration, bounds.acceleration.hi + slack(rc));
      });
}

TEST(Properties, TheBoxCornersArePositionsPlusAndMinusOne) {
  const ModelFamily f = family_from_half_widths({1, 0.2, 0.2, 0.1, 0.2}).value();
  const JointModel upper = model_at(f, {1, 1, -1}).value();
  EXPECT_EQ(upper.inertia, f.inertia.hi);
  EXPECT_EQ(upper.damping, f.damping.hi);
  EXPECT_EQ(upper.disturbance, f.disturbance.lo);
  const JointModel lower = model_at(f, {-1, -1, 1}).value();
  EXPECT_EQ(lower.inertia, f.inertia.lo);
  EXPECT_EQ(lower.damping, f.damping.lo);
  EXPECT_EQ(lower.disturbance, f.disturbance.hi);
}

}  // namespace
}  // namespace accel
