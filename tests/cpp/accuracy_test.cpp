// The plain bound against the exact rational reference (GMP): every end
// within the error bound bounds.hpp states (Accuracy), which the result
// carries; and the cases where the old tau-first evaluation cancelled.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "accel/bounds.hpp"
#include "accel/parameters.hpp"
#include "exact_reference.hpp"

namespace accel {
namespace {

namespace ref = reference;

// |computed - exact| <= bound, exactly.
bool within(double computed, const mpq_class& exact, double bound) {
  return abs(mpq_class(computed) - exact) <= mpq_class(bound);
}

// Checks every end of the plain bound of p against the exact one; returns
// what is wrong, or "".
std::string violation(const ParameterSet& p) {
  const auto c = resolve_case(p);
  if (!c.ok()) return "";
  const auto bounds = acceleration_bounds(c.value().family, c.value().command);
  if (!bounds.ok()) return "";
  const AccelerationBounds& b = bounds.value();
  const Accuracy& e = b.accuracy;
  const ref::ExactBounds x = ref::exact_bounds(ref::exact_parameters(p));
  std::string wrong;
  const auto check = [&](const char* what, double computed, const mpq_class& exact, double bound) {
    if (!within(computed, exact, bound)) {
      wrong += std::string(what) + " " + std::to_string(computed) + " vs " +
               std::to_string(exact.get_d()) + " beyond " + std::to_string(bound) + "; ";
    }
  };
  check("N_min", b.numerator.lo, x.n_min, e.numerator.at_min);
  check("N_max", b.numerator.hi, x.n_max, e.numerator.at_max);
  check("a_min", b.acceleration.lo, x.a_min, e.acceleration.at_min);
  check("a_max", b.acceleration.hi, x.a_max, e.acceleration.at_max);
  for (std::size_t k = 0; k < 4; ++k) {
    const bool low = b.candidates[k].numerator == End::min;
    check("candidate", b.candidates[k].acceleration, x.candidates[k],
          low ? e.acceleration.at_min : e.acceleration.at_max);
  }
  if (x.worst_error) check("worst error", *b.worst_error, *x.worst_error, *e.worst_error);
  return wrong;
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A magnitude spread over many binades, either sign when asked.
double spread(std::mt19937_64& rng, int from, int to, bool signed_value) {
  const double x = std::ldexp(uniform(rng, 1, 2), static_cast<int>(rng() % (to - from + 1)) + from);
  return signed_value && rng() % 2 ? -x : x;
}

TEST(Accuracy, EveryEndIsWithinItsStatedBoundOfTheExactValue) {
  std::mt19937_64 rng(2718);
  int checked = 0;
  for (int trial = 0; trial < 30'000; ++trial) {
    ParameterSet p;
    p.j_hat = spread(rng, -20, 20, false);
    p.b_hat = spread(rng, -30, 60, false);
    p.velocity = spread(rng, -30, 30, true);
    if (rng() % 7 == 0) p.velocity = 0;
    const int form = static_cast<int>(rng() % 3);
    if (form == 2) {  // ranges; Jhat need not lie in [J_min, J_max]
      const double j = spread(rng, -20, 20, false);
      p.j_min = j;
      p.j_max = j * uniform(rng, 1, rng() % 2 ? 1.5 : 1e6);
      p.b_min = *p.b_hat * uniform(rng, 0, 1);
      p.b_max = *p.b_min + spread(rng, -30, 60, false);
      p.d_min = -spread(rng, -30, 30, false);
      p.d_max = *p.d_min + spread(rng, -30, 31, false);
    } else {
      p.r_j = *p.j_hat * uniform(rng, 0, 0.999);
      p.r_b = *p.b_hat * uniform(rng, 0, 1);
      p.d_max = rng() % 4 == 0 ? 0 : spread(rng, -30, 30, false);
    }
    if (form == 1) {
      p.torque = spread(rng, -30, 60, true);
    } else if (rng() % 2) {
      p.a_des = spread(rng, -30, 30, true);
    } else {
      // A request near a kink, where an end's terms cancel: Jhat a_des ~ -(W v + d).
      const double offset = (*p.b_hat - (p.b_max ? *p.b_max : *p.b_hat + *p.r_b)) * *p.velocity +
                            (p.d_min ? *p.d_min : -*p.d_max);
      p.a_des = -offset / *p.j_hat * (1 + uniform(rng, -1e-9, 1e-9));
    }
    // A tenth of the cases among subnormals, where the products underflow.
    if (trial % 10 == 0) {
      for (auto field : {&ParameterSet::b_hat, &ParameterSet::r_b, &ParameterSet::b_min,
                         &ParameterSet::b_max, &ParameterSet::d_min, &ParameterSet::d_max,
                         &ParameterSet::a_des, &ParameterSet::torque}) {
        if (p.*field) p.*field = std::ldexp(*(p.*field), -1040);
      }
    }
    SCOPED_TRACE(trial);
    const std::string wrong = violation(p);
    ASSERT_EQ(wrong, "");
    checked += resolve_case(p).ok();
  }
  EXPECT_GT(checked, 25'000);
}

// The cases of issue 18, where tau = Jhat a_des + Bhat v rounded first swamped
// a small request.
TEST(Accuracy, ALargeBhatVNoLongerSwampsASmallRequest) {
  ParameterSet p;
  p.j_hat = 0.5;
  p.b_hat = 50;
  p.r_j = 0.05;
  p.r_b = 0;
  p.d_max = 0;
  p.velocity = 10;
  p.a_des = 0.001;
  const Case c = resolve_case(p).value();
  AccelerationBounds b = acceleration_bounds(c.family, c.command).value();
  // 0.0005/0.45, rounded once, where the old sum gave 0.0011111111110848368.
  EXPECT_EQ(b.acceleration.hi, 0.0005 / 0.45);
  EXPECT_EQ(violation(p), "");
  p.r_j = 0;
  const Case exact = resolve_case(p).value();
  b = acceleration_bounds(exact.family, exact.command).value();
  EXPECT_EQ(b.acceleration.lo, 0.001);
  EXPECT_EQ(b.acceleration.hi, 0.001);
  EXPECT_EQ(*b.worst_error, 0);
  p.b_hat = 1e17;
  p.velocity = 1;
  p.j_hat = 1;
  p.a_des = 1;
  const Case large = resolve_case(p).value();
  b = acceleration_bounds(large.family, large.command).value();
  EXPECT_EQ(b.acceleration.lo, 1);  // was 0
  EXPECT_EQ(b.acceleration.hi, 1);
  EXPECT_EQ(*b.worst_error, 0);  // was 1
  EXPECT_EQ(b.torque, 1e17);     // the command itself is the rounded 1e17 + 1
}

TEST(Accuracy, TheBoundIsSmallWhereNothingCancelsAndSaysSoWhereItDoes) {
  ParameterSet p;
  p.j_hat = 1;
  p.b_hat = 0.2;
  p.r_j = 0.2;
  p.r_b = 0.1;
  p.d_max = 0.2;
  p.velocity = 1;
  p.a_des = 1;
  Case c = resolve_case(p).value();
  AccelerationBounds b = acceleration_bounds(c.family, c.command).value();
  // S = 1 + 0.1 + 0.2 and J_min = 0.8: 8u S / J_min, about 1.44e-15.
  EXPECT_LT(b.accuracy.acceleration.at_max, 1.45e-15);
  EXPECT_GT(b.accuracy.acceleration.at_max, 1.44e-15);
  // A given torque that the damping term almost cancels: the bound is that
  // of the terms, far above the result.
  p.a_des.reset();
  p.torque = 1e17;
  p.b_hat = 1e17;
  p.r_b = 0;
  c = resolve_case(p).value();
  b = acceleration_bounds(c.family, c.command).value();
  EXPECT_GT(b.accuracy.acceleration.at_max, 1);
  EXPECT_EQ(violation(p), "");
}

}  // namespace
}  // namespace accel
