// The band across velocity: every point the bound of acceleration_bounds bit
// for bit and within rounding of the exact (GMP) band, on both sides of v = 0;
// the kinks present, so the exact band is linear between the points; the
// damping error closing the band at rest.
#include "accel/velocity_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "exact_reference.hpp"

namespace accel {
namespace {

ParameterSet lesson_at(double v, double a_des, double r_j = 0.2, double r_b = 0.1,
                       double d_max = 0.2) {
  ParameterSet p;
  p.j_hat = 1.0;
  p.b_hat = 0.2;
  p.r_j = r_j;
  p.r_b = r_b;
  p.d_max = d_max;
  p.velocity = v;
  p.a_des = a_des;
  return p;
}

reference::ExactBounds exact_at(const ParameterSet& p) {
  return reference::exact_bounds(reference::exact_parameters(p));
}

TEST(VelocityBand, EveryPointIsTheBoundAtThatSpeedBitForBit) {
  const ModelFamily family = resolve_family(lesson_at(0, 0)).value();
  const auto band = sweep_velocity_band(family, 1.0, {-2, 2, 201}, JointModel{1.1, 0.25, -0.1});
  ASSERT_TRUE(band.ok()) << band.error();
  const VelocityBand& b = band.value();
  ASSERT_GE(b.v.size(), 201u);
  EXPECT_EQ(b.v.front(), -2);
  EXPECT_EQ(b.v.back(), 2);
  for (std::size_t i = 0; i < b.v.size(); ++i) {
    const auto command = nominal_command(family, b.v[i], 1.0).value();
    const auto bounds = acceleration_bounds(family, command).value();
    ASSERT_EQ(b.a_min[i], bounds.acceleration.lo) << b.v[i];
    ASSERT_EQ(b.a_max[i], bounds.acceleration.hi) << b.v[i];
    ASSERT_EQ(b.nominal[i], 1.0);
    ASSERT_EQ(b.selected[i],
              model_response(family, command, {1.1, 0.25, -0.1}).value().acceleration);
    if (i > 0) {
      ASSERT_LT(b.v[i - 1], b.v[i]);
    }
  }
  // The lesson's case sits on the sweep: v = 1 gives [0.583333, 1.625000].
  const auto at_one = std::find(b.v.begin(), b.v.end(), 1.0) - b.v.begin();
  EXPECT_NEAR(b.a_min[at_one], 0.7 / 1.2, 1e-15);
  EXPECT_NEAR(b.a_max[at_one], 1.625, 1e-15);
}

TEST(VelocityBand, MatchesTheExactBandAtRandomSpeedsOnBothSidesOfRest) {
  std::mt19937_64 random(20261218);
  std::uniform_real_distribution<double> speed(-3, 3), request(-2, 2), width(0, 0.5);
  for (int trial = 0; trial < 400; ++trial) {
    const double a_des = request(random);
    const double r_j = width(random), r_b = width(random) / 5, d = width(random);
    const ModelFamily family = resolve_family(lesson_at(0, a_des, r_j, r_b, d)).value();
    const double v = trial % 4 == 0 ? -speed(random) * 1e-9 : speed(random);
    // Five points around v and the kinks among them (v = 0 for a small v).
    const auto band = sweep_velocity_band(family, a_des, {v - 1, v + 1, 5});
    ASSERT_TRUE(band.ok());
    const VelocityBand& b = band.value();
    for (std::size_t i = 0; i < b.v.size(); ++i) {
      const auto exact = exact_at(lesson_at(b.v[i], a_des, r_j, r_b, d));
      const double scale = 1e-14 * (1 + std::abs(a_des) + std::abs(b.v[i]));
      EXPECT_NEAR(b.a_min[i], exact.a_min.get_d(), scale) << "v = " << b.v[i];
      EXPECT_NEAR(b.a_max[i], exact.a_max.get_d(), scale) << "v = " << b.v[i];
    }
  }
}

TEST(VelocityBand, TheExactBandIsLinearBetweenItsPoints) {
  // Boxes whose numerator ends cross zero inside the sweep on either side of 0.
  for (const double a_des : {1.0, -1.0, 0.0, 0.15, -0.3}) {
    for (const double r_b : {0.1, 0.0, 0.19}) {
      const ParameterSet at_rest = lesson_at(0, a_des, 0.2, r_b, 0.2);
      const ModelFamily family = resolve_family(at_rest).value();
      const auto band = sweep_velocity_band(family, a_des, {-30, 30, 7});
      ASSERT_TRUE(band.ok());
      const std::vector<double>& v = band.value().v;
      for (std::size_t i = 0; i + 1 < v.size(); ++i) {
        const auto left = exact_at(lesson_at(v[i], a_des, 0.2, r_b, 0.2));
        const auto right = exact_at(lesson_at(v[i + 1], a_des, 0.2, r_b, 0.2));
        const auto mid = exact_at(lesson_at(v[i] / 2 + v[i + 1] / 2, a_des, 0.2, r_b, 0.2));
        const double tolerance = 1e-9;
        EXPECT_NEAR(mid.a_min.get_d(), mpq_class((left.a_min + right.a_min) / 2).get_d(), tolerance)
            << "a_des " << a_des << " rB " << r_b << " between v = " << v[i] << " and " << v[i + 1];
        EXPECT_NEAR(mid.a_max.get_d(), mpq_class((left.a_max + right.a_max) / 2).get_d(), tolerance)
            << "a_des " << a_des << " rB " << r_b << " between v = " << v[i] << " and " << v[i + 1];
      }
    }
  }
}

TEST(VelocityBand, KinksAreRestAndTheNumeratorsZeroCrossings) {
  // a_des = 1, default box: N_min = 0.8 - 0.1 v (v >= 0) is zero at v = 8
  // and N_min = 0.8 + 0.1 v (v < 0) at v = -8; N_max = 1.2 + 0.1 v (v >= 0)
  // and 1.2 - 0.1 v (v < 0) stay positive.
  const ModelFamily family = resolve_family(lesson_at(0, 0)).value();
  const auto kinks = velocity_kinks(family, 1.0, -10, 10);
  ASSERT_EQ(kinks.size(), 3u);
  EXPECT_NEAR(kinks[0], -8, 1e-12);
  EXPECT_EQ(kinks[1], 0);
  EXPECT_NEAR(kinks[2], 8, 1e-12);
}

TEST(VelocityBand, DampingErrorVanishesAtRest) {
  // rJ = 0 and D = 0: only damping is uncertain, and at v = 0 the band is the request.
  const ModelFamily family = resolve_family(lesson_at(0, 0, 0, 0.1, 0)).value();
  const auto band = sweep_velocity_band(family, 1.0, {-2, 2, 201});
  ASSERT_TRUE(band.ok());
  const VelocityBand& b = band.value();
  for (std::size_t i = 0; i < b.v.size(); ++i) {
    if (b.v[i] == 0) {
      EXPECT_EQ(b.a_min[i], 1.0);
      EXPECT_EQ(b.a_max[i], 1.0);
    } else {
      // |(Bhat - B) v| <= rB |v|: the width is 2 rB |v| / J.
      EXPECT_NEAR(b.a_max[i] - b.a_min[i], 0.2 * std::abs(b.v[i]), 1e-14) << b.v[i];
    }
  }
}

TEST(VelocityBand, CertifiedEndsEncloseTheExactBand) {
  IntervalParameterSet parameters;
  for (const auto& [key, text] : {std::pair{"jHat", "1"},
                                  {"bHat", "0.2"},
                                  {"rJ", "0.2"},
                                  {"rB", "0.1"},
                                  {"dMax", "0.2"},
                                  {"v", "1"},
                                  {"aDes", "0.3"}}) {
    ASSERT_FALSE(parameters.set_decimal(key, text));
  }
  const auto band = certified_velocity_band(parameters, {-2, 2, 41});
  ASSERT_TRUE(band.ok()) << band.error();
  const VelocityBand& b = band.value();
  for (std::size_t i = 0; i < b.v.size(); ++i) {
    // The exact band for the decimals as typed: 0.2 and 0.3 as exact reals.
    reference::ExactParameters exact;
    exact.j_hat = mpq_class(1);
    exact.b_hat = mpq_class(1, 5);
    exact.r_j = mpq_class(1, 5);
    exact.r_b = mpq_class(1, 10);
    exact.d_max = mpq_class(1, 5);
    exact.velocity = mpq_class(b.v[i]);
    exact.a_des = mpq_class(3, 10);
    const auto e = reference::exact_bounds(exact);
    EXPECT_TRUE(reference::at_or_below(b.a_min[i], e.a_min)) << b.v[i];
    EXPECT_TRUE(reference::at_or_above(b.a_max[i], e.a_max)) << b.v[i];
    EXPECT_LE(b.a_max[i] - b.a_min[i], e.a_max.get_d() - e.a_min.get_d() + 1e-12);
  }
}

TEST(VelocityBand, RulesNameTheKey) {
  const ModelFamily family = resolve_family(lesson_at(0, 0)).value();
  const auto reversed = sweep_velocity_band(family, 1.0, {2, -2, 201});
  EXPECT_EQ(reversed.error(), "v to must be > v from = 2, got -2");
  EXPECT_EQ(reversed.input_error().keys, std::vector<std::string>{"to"});
  EXPECT_EQ(sweep_velocity_band(family, 1.0, {NAN, 2, 201}).error(),
            "v from must be finite, got nan");
  EXPECT_EQ(sweep_velocity_band(family, NAN, {-2, 2, 201}).error(),
            nominal_command(family, 0, NAN).error());
  EXPECT_EQ(sweep_velocity_band(family, 1.0, {-2, 2, 1}).error(), sweep_points(1).error());
}

}  // namespace
}  // namespace accel
