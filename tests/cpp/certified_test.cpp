// Certified bounds against an exact rational reference (GMP): containment
// always, and the tightest doubles wherever the core claims them, which it
// must in the documented range.
#include "accel/certified.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "accel/decimal_text.hpp"
#include "exact_reference.hpp"
#include "lesson_decimals.hpp"

namespace accel {
namespace {

namespace ref = reference;
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();

ParameterSet lesson(double a_des) {
  ParameterSet p;
  p.j_hat = 1;
  p.b_hat = 0.2;
  p.r_j = 0.2;
  p.r_b = 0.1;
  p.d_max = 0.2;
  p.velocity = 1;
  p.a_des = a_des;
  return p;
}

ParameterSet ranges(Interval j, Interval b, Interval d, double velocity, double torque) {
  ParameterSet p;
  p.j_hat = j.lo;
  p.b_hat = b.lo;
  p.j_min = j.lo;
  p.j_max = j.hi;
  p.b_min = b.lo;
  p.b_max = b.hi;
  p.d_min = d.lo;
  p.d_max = d.hi;
  p.velocity = velocity;
  p.torque = torque;
  return p;
}

CertifiedBounds certified(const ParameterSet& p) {
  const auto result = certified_bounds(IntervalParameterSet::points(p));
  EXPECT_TRUE(result.ok()) << result.error();
  return result.value();
}

// The violation (empty if none) of a case the core must accept.
std::string violation(const ParameterSet& p) {
  return ref::violation(certified(p), ref::exact_bounds(ref::exact_parameters(p)), true);
}

TEST(CertifiedSeed, AMaxIsTheSmallestDoubleAboveTheExactQuotient) {
  const CertifiedBounds b = certified(lesson(1));
  // N_max / J_min = (Jhat a_des + rB v + D) / (Jhat - rB) in the doubles' exact values.
  const mpq_class exact_a_max =
      (mpq_class(1) + mpq_class(0.1) + mpq_class(0.2)) / (mpq_class(1) - mpq_class(0.2));
  EXPECT_GT(exact_a_max, mpq_class(1.625));  // 1.625 is only the rounded display
  EXPECT_TRUE(ref::is_ceil(b.acceleration.hi, exact_a_max));
  EXPECT_EQ(b.acceleration.hi, std::nextafter(1.625, 2.0));
  EXPECT_TRUE(b.tightest);
  EXPECT_EQ(violation(lesson(1)), "");
}

TEST(CertifiedSeed, TableRowsDisplayOutwardAroundTheLessonsValues) {
  EXPECT_EQ(format_outward(certified(lesson(1)).acceleration, 6), "[0.583333, 1.625001]");
  EXPECT_EQ(format_outward(certified(lesson(-1)).acceleration, 6), "[-1.625001, -0.583333]");
  EXPECT_EQ(format_outward(certified(lesson(0)).acceleration, 6), "[-0.375001, 0.375001]");
  for (const double a : {1.0, -1.0, 0.0}) EXPECT_EQ(violation(lesson(a)), "") << a;
}

TEST(CertifiedSeed, AttainingCandidatesMatchTheLesson) {
  // a_des = +1: a_min = N_min/J_max, a_max = N_max/J_min (candidates 1 and 2).
  const auto c = certified(lesson(1)).candidates;
  EXPECT_TRUE(c[1].attains_min && c[2].attains_max);
  EXPECT_FALSE(c[0].attains_min || c[3].attains_min || c[0].attains_max || c[3].attains_max);
}

TEST(CertifiedEdges, ExactlyZeroNumerator) {
  ParameterSet p = lesson(0);
  p.velocity = 0;
  p.d_max = 0;
  const CertifiedBounds b = certified(p);
  EXPECT_EQ(b.numerator.lo, 0);
  EXPECT_EQ(b.numerator.hi, 0);
  EXPECT_EQ(b.acceleration.lo, 0);
  EXPECT_EQ(b.acceleration.hi, 0);
  EXPECT_EQ(*b.worst_error, 0);
  for (const auto& c : b.candidates) EXPECT_TRUE(c.attains_min && c.attains_max);
  EXPECT_EQ(violation(p), "");
}

TEST(CertifiedEdges, SignedZerosGiveZeros) {
  ParameterSet p = lesson(-0.0);
  p.velocity = -0.0;
  p.d_max = -0.0;
  p.r_b = -0.0;
  const CertifiedBounds b = certified(p);
  EXPECT_EQ(b.acceleration.lo, 0);
  EXPECT_EQ(b.acceleration.hi, 0);
  EXPECT_FALSE(std::signbit(b.acceleration.lo) || std::signbit(b.acceleration.hi));
  EXPECT_EQ(violation(p), "");
}

TEST(CertifiedEdges, PointBoxGivesTheRequestExactly) {
  // J = Jhat, B = Bhat, d = 0: a = a_des exactly, which rounded arithmetic
  // (tau = fl(Jhat a_des + Bhat v), then / Jhat) cannot promise.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 200; ++i) {
    ParameterSet p;
    p.j_hat = std::fabs(u(rng)) + 0.01;
    p.b_hat = std::fabs(u(rng));
    p.r_j = p.r_b = p.d_max = 0;
    p.velocity = u(rng);
    p.a_des = u(rng);
    const CertifiedBounds b = certified(p);
    EXPECT_EQ(b.acceleration.lo, *p.a_des);
    EXPECT_EQ(b.acceleration.hi, *p.a_des);
    EXPECT_EQ(*b.worst_error, 0);
  }
}

TEST(CertifiedEdges, EqualInertiaEnds) {
  EXPECT_EQ(violation(ranges({0.3, 0.3}, {0.1, 0.7}, {-0.2, 0.1}, -3, 0.1)), "");
  const auto b = certified(ranges({0.3, 0.3}, {0, 0}, {0, 0}, 1, 0.1));
  EXPECT_TRUE(ref::is_floor(b.acceleration.lo, mpq_class(0.1) / mpq_class(0.3)));
  EXPECT_TRUE(ref::is_ceil(b.acceleration.hi, mpq_class(0.1) / mpq_class(0.3)));
}

TEST(CertifiedEdges, WidthNearTheNominal) {
  ParameterSet p = lesson(0.7);
  p.r_j = std::nextafter(1.0, 0.0);  // J_min = 2^-53
  EXPECT_EQ(violation(p), "");
  EXPECT_TRUE(certified(p).tightest);
}

TEST(CertifiedEdges, OverflowGoesToTheOuterInfinity) {
  const double j = std::ldexp(1.0, -100);
  const auto above = certified(ranges({j, j}, {0, 0}, {0, 0}, 0, 1e300));
  EXPECT_EQ(above.acceleration.lo, kMax);
  EXPECT_EQ(above.acceleration.hi, kInf);
  const auto below = certified(ranges({j, j}, {0, 0}, {0, 0}, 0, -1e300));
  EXPECT_EQ(below.acceleration.lo, -kInf);
  EXPECT_EQ(below.acceleration.hi, -kMax);
  EXPECT_EQ(violation(ranges({j, j}, {0, 0}, {0, 0}, 0, 1e300)), "");
}

TEST(CertifiedEdges, SubnormalResults) {
  const double j = std::ldexp(1.0, 590);
  // 3 2^-1070 is a subnormal double: exact.
  const auto exact = certified(ranges({j, j}, {0, 0}, {0, 0}, 0, std::ldexp(3.0, -480)));
  EXPECT_EQ(exact.acceleration.lo, std::ldexp(3.0, -1070));
  EXPECT_EQ(exact.acceleration.hi, std::ldexp(3.0, -1070));
  // 2^-1100 lies between 0 and the smallest subnormal.
  const auto tiny = certified(ranges({j, j}, {0, 0}, {0, 0}, 0, std::ldexp(1.0, -510)));
  EXPECT_EQ(tiny.acceleration.lo, 0);
  EXPECT_EQ(tiny.acceleration.hi, kTiny);
  EXPECT_EQ(violation(ranges({j, j}, {0, 0}, {0, 0}, 0, std::ldexp(1.0, -510))), "");
}

TEST(CertifiedEdges, BeyondTheRangeStillEncloses) {
  // Full 53-bit mantissas, so that low bits matter.
  const auto full = [](int exponent) { return std::ldexp(1 + 0x1p-52, exponent); };
  // N = Jhat a_des + rB v + D sums about 2^-1060 and 2^999: the product's low
  // bits lie below 2^-1074 once scaled, so the quotients fall back.
  ParameterSet p = lesson(full(-60));
  p.j_hat = full(-1000);
  p.r_j = 0;
  p.b_hat = std::ldexp(1.0, 500);
  p.r_b = std::ldexp(1.0, 499);
  p.velocity = std::ldexp(1.0, 500);
  p.d_max = 0;
  EXPECT_FALSE(certified(p).tightest);
  EXPECT_EQ(violation(p), "");
  // Comparing the corners of W v = (Bhat - B) v needs 2^1020 - 2^-1020: the
  // whole bound falls back to interval arithmetic.
  ParameterSet q = ranges({1, 1}, {full(-1020), full(-1020)}, {0, 0}, 1, 0);
  q.torque.reset();
  q.a_des = 1;
  q.b_hat = std::ldexp(1.0, 1020);
  EXPECT_FALSE(certified(q).tightest);
  EXPECT_EQ(violation(q), "");
}

// The floating-point filter (core/src/filter.hpp) decides most signs and
// quotients; these cases sit on its edges, where it must decide exactly or
// decline to the exact path, and each is checked against the rational
// reference (tightest too wherever the core claims it).

TEST(CertifiedFilterEdges, RemaindersOfExactlyZero) {
  // N/J exactly a double: each candidate's remainder n - q J is zero.
  for (const double torque : {3.0, -3.0, 0.375, 0x1.8p-400, -0x1.8p400}) {
    const ParameterSet p = ranges({0.75, 1.5}, {0, 0}, {0, 0}, 1, torque);
    const CertifiedBounds b = certified(p);
    EXPECT_EQ(b.acceleration.lo, torque > 0 ? torque / 1.5 : torque / 0.75) << torque;
    EXPECT_EQ(b.acceleration.hi, torque > 0 ? torque / 0.75 : torque / 1.5) << torque;
    for (const auto& c : b.candidates) EXPECT_EQ(c.acceleration.lo, c.acceleration.hi) << torque;
    EXPECT_TRUE(b.tightest);
    EXPECT_EQ(violation(p), "") << torque;
  }
  // A point box: a = a_des exactly, and the worst error's numerator
  // N - a_des J (the quotient with a shift) is exactly zero.
  for (const double a_des : {0.7, -1e-3, 0x1.fffffffffffffp-3, 3.0}) {
    ParameterSet p = lesson(a_des);
    p.j_hat = 0.3;
    p.r_j = p.r_b = p.d_max = 0;
    const CertifiedBounds b = certified(p);
    EXPECT_EQ(b.acceleration.lo, a_des);
    EXPECT_EQ(b.acceleration.hi, a_des);
    EXPECT_EQ(*b.worst_error, 0);
    EXPECT_TRUE(b.tightest);
    EXPECT_EQ(violation(p), "") << a_des;
  }
  // Dyadic boxes, where exact quotients are common: ends one step apart.
  for (int k = 1; k <= 64; ++k) {
    const ParameterSet p = ranges({0.25 * k, 0.25 * k + 0.5}, {0.5, 0.75}, {-0.25 * k, 0.125},
                                  k % 2 ? 2.0 : -0.5, 0.125 * k);
    EXPECT_EQ(violation(p), "") << k;
    EXPECT_TRUE(certified(p).tightest) << k;
  }
}

TEST(CertifiedFilterEdges, ResultsAroundTheSmallestNormalAndBelow) {
  // a = torque / (3 2^520): around 2^-1022 and down through the subnormals
  // to below 2^-1074, where the quotients leave the filter's window.
  const double j = std::ldexp(3.0, 520);
  for (int exponent = -495; exponent >= -560; exponent -= 5) {
    for (const double m : {1.0, 1 + 0x1p-52, 1.5, 2 - 0x1p-52}) {
      for (const double sign : {1.0, -1.0}) {
        const double torque = sign * std::ldexp(m, exponent);
        const ParameterSet p = ranges({j, j}, {0, 0}, {0, 0}, 0, torque);
        EXPECT_EQ(violation(p), "") << torque;
      }
    }
  }
  // The smallest normal itself, exactly (j a power of two), and its neighbours.
  const double power = std::ldexp(1.0, 522);
  for (const double torque : {0x1p-500, std::nextafter(0x1p-500, 0.0), 0x1.0000000000001p-500}) {
    const CertifiedBounds b = certified(ranges({power, power}, {0, 0}, {0, 0}, 0, torque));
    EXPECT_TRUE(ref::is_floor(b.acceleration.lo, mpq_class(torque) / mpq_class(power)));
    EXPECT_TRUE(ref::is_ceil(b.acceleration.hi, mpq_class(torque) / mpq_class(power)));
  }
}

TEST(CertifiedFilterEdges, ProductsAndQuotientsAtTheWindowsEdges) {
  // The filter works inside [2^-900, 2^900] (factors and products) and
  // trusts products of inputs inside [2^-450, 2^450]; these straddle both.
  const auto full = [](int exponent) { return std::ldexp(1 + 0x1p-52, exponent); };
  for (const int e : {-452, -451, -450, -449, 449, 450, 451}) {
    ParameterSet p = lesson(full(e));
    p.j_hat = full(e);
    p.r_j = full(e - 2);
    p.b_hat = 0.2;
    EXPECT_EQ(violation(p), "") << e;
    EXPECT_EQ(violation(ranges({full(e), full(e + 1)}, {0, 0.25}, {-full(-e), full(-e)}, full(e),
                               full(-e))),
              "")
        << e;
  }
  // Quotients of 2^899 and 2^901, 2^-899 and 2^-901.
  for (const int e : {-901, -900, -899, 899, 900, 901}) {
    const double j = full(e > 0 ? -450 : 450);
    const double torque = full(e > 0 ? e - 450 : e + 450);
    EXPECT_EQ(violation(ranges({j, 3 * j}, {0, 0}, {-torque / 4, 0}, 0, torque)), "") << e;
  }
  // A request far outside the window, so that the worst error's shift is.
  for (const int e : {-1000, -600, 600, 1000}) {
    ParameterSet p = lesson(full(e));
    EXPECT_EQ(violation(p), "") << e;
  }
}

TEST(CertifiedFilterEdges, NearlyCancellingNumerators) {
  // The lesson's band kinks at a_des = +-0.3, where N_max or N_min is zero
  // in real arithmetic: the doubles around them leave N a few ulps of its
  // terms or less, where the filter rebuilds the numerator exactly.
  for (const double kink : {0.3, -0.3}) {
    double a_des = kink;
    for (int i = 0; i < 8; ++i) a_des = std::nextafter(a_des, -kInf);
    for (int i = 0; i < 16; ++i, a_des = std::nextafter(a_des, kInf)) {
      EXPECT_EQ(violation(lesson(a_des)), "") << a_des;
      EXPECT_TRUE(certified(lesson(a_des)).tightest) << a_des;
    }
  }
  // Torques that cancel B v + d to within an ulp, and exactly.
  for (const double velocity : {1.0, 0.7, -3.1}) {
    const double offset = 0.45 * velocity + 0.1;
    for (const double torque : {offset, std::nextafter(offset, 0.0), std::nextafter(offset, 9.0)}) {
      const ParameterSet p = ranges({0.8, 1.2}, {0.45, 0.45}, {-0.1, -0.1}, velocity, torque);
      EXPECT_EQ(violation(p), "") << velocity << " " << torque;
      EXPECT_TRUE(certified(p).tightest);
    }
  }
}

// Random cases in families that stress different parts of the argument.
enum class Regime { lesson, dyadic, random, wide, cancelling, extreme };

class CaseGenerator {
 public:
  explicit CaseGenerator(std::uint64_t seed) : rng_(seed) {}

  ParameterSet next(Regime regime) {
    regime_ = regime;
    return chance(0.5) ? half_widths() : explicit_ranges();
  }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  double positive() {
    switch (regime_) {
      case Regime::lesson:
        return integer(1, 40) * (chance(0.5) ? 0.1 : 0.01);
      case Regime::dyadic:
        return integer(1, 16) * 0.25;
      case Regime::random:
      case Regime::cancelling:
        return random_double(-30, 30);
      case Regime::wide:
        return random_double(-120, 120);
      case Regime::extreme:
        if (chance(0.05)) return kMax;
        if (chance(0.05)) return kTiny * integer(1, 1000);
        return random_double(-1074, 1023);
    }
    return 1;
  }
  double random_double(int min_exponent, int max_exponent) {
    const double mantissa = 1 + std::ldexp(static_cast<double>(rng_() >> 11), -53);
    return std::ldexp(mantissa, integer(min_exponent, max_exponent));
  }
  double nonnegative() { return chance(0.15) ? (chance(0.5) ? 0.0 : -0.0) : positive(); }
  double any() { return chance(0.5) ? nonnegative() : -nonnegative(); }
  // A fraction of x, or x itself: equal ends and widths near the nominal.
  double part_of(double x) {
    if (chance(0.2)) return x;
    if (chance(0.1)) return std::nextafter(x, 0.0);
    return x * std::uniform_real_distribution<double>(0, 1)(rng_);
  }

  ParameterSet half_widths() {
    ParameterSet p;
    p.j_hat = positive();
    p.r_j = chance(0.2) ? 0 : part_of(*p.j_hat);
    p.b_hat = nonnegative();
    p.r_b = chance(0.2) ? 0 : part_of(*p.b_hat);
    p.d_max = nonnegative();
    p.velocity = any();
    const double offset = std::fabs(*p.r_b * *p.velocity) + *p.d_max;
    // Cancelling: a numerator end at (or next to) zero.
    if (chance(0.5)) {
      p.a_des = regime_ == Regime::cancelling ? (chance(0.5) ? 1 : -1) * offset / *p.j_hat : any();
    } else {
      p.torque = regime_ == Regime::cancelling ? *p.b_hat * *p.velocity + offset : any();
    }
    return p;
  }

  ParameterSet explicit_ranges() {
    ParameterSet p;
    p.j_min = positive();
    p.j_max = *p.j_min + (chance(0.3) ? 0 : positive());
    p.b_min = nonnegative();
    p.b_max = *p.b_min + (chance(0.3) ? 0 : nonnegative());
    p.d_min = any();
    p.d_max = *p.d_min + (chance(0.3) ? 0 : nonnegative());
    p.j_hat = chance(0.5) ? *p.j_min : positive();
    p.b_hat = chance(0.5) ? *p.b_max : nonnegative();
    p.velocity = any();
    if (chance(0.5)) {
      p.a_des = regime_ == Regime::cancelling
                    ? (*p.b_max * *p.velocity - *p.b_hat * *p.velocity - *p.d_min) / *p.j_hat
                    : any();
    } else {
      p.torque = regime_ == Regime::cancelling ? *p.b_min * *p.velocity - *p.d_max : any();
    }
    return p;
  }

  std::mt19937_64 rng_;
  Regime regime_ = Regime::lesson;
};

TEST(CertifiedRandom, HundredThousandCasesEncloseAndAreTightest) {
  constexpr int kCases = 100'000;
  CaseGenerator generate(20240601);
  const Regime regimes[] = {Regime::lesson, Regime::dyadic,     Regime::random,
                            Regime::wide,   Regime::cancelling, Regime::extreme};
  int accepted = 0;
  int tightest_extreme = 0;
  int extreme = 0;
  int failures = 0;
  for (int i = 0; accepted < kCases; ++i) {
    const Regime regime = regimes[i % 6];
    const ParameterSet p = generate.next(regime);
    const auto result = certified_bounds(IntervalParameterSet::points(p));
    if (!result.ok()) continue;
    ++accepted;
    const CertifiedBounds& b = result.value();
    const std::string wrong = ref::violation(b, ref::exact_bounds(ref::exact_parameters(p)), true);
    // Outside the extreme regime every input and result is well inside [2^-490, 2^490].
    const bool must_be_tightest = regime != Regime::extreme;
    if (regime == Regime::extreme) {
      ++extreme;
      tightest_extreme += b.tightest;
    }
    if ((!wrong.empty() || (must_be_tightest && !b.tightest)) && failures++ < 10) {
      ADD_FAILURE() << "case " << i << ": " << wrong << (b.tightest ? "" : "not tightest");
    }
  }
  EXPECT_EQ(failures, 0);
  std::cout << accepted << " cases; extreme magnitudes: " << tightest_extreme << " of " << extreme
            << " tightest, the rest enclosed by the fallback\n";
}

TEST(CertifiedIntervals, DecimalInputsEncloseTheExactDecimalAnswer) {
  // The lesson's defaults typed as decimals: a_max is exactly 1.3/0.8 = 1.625.
  const IntervalParameterSet p = test::lesson_decimals();
  const auto b = certified_bounds(p);
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_TRUE(ref::at_or_below(b.value().acceleration.lo, mpq_class(7, 12)));
  EXPECT_TRUE(ref::at_or_above(b.value().acceleration.hi, mpq_class(13, 8)));
  EXPECT_EQ(format_outward(b.value().acceleration, 6), "[0.583333, 1.625001]");
}

// Doubles from x up to y, counted in steps of one ulp.
long ulps_apart(double x, double y) {
  long steps = 0;
  for (double z = std::min(x, y); z < std::max(x, y); z = std::nextafter(z, kInf)) ++steps;
  return steps;
}

double floor_of(const mpq_class& q) {
  double x = q.get_d();
  while (!ref::at_or_below(x, q)) x = std::nextafter(x, -kInf);
  while (ref::at_or_below(std::nextafter(x, kInf), q)) x = std::nextafter(x, kInf);
  return x;
}

TEST(CertifiedIntervals, RandomDecimalInputsEncloseAndAreNearlyTight) {
  std::mt19937_64 rng(17);
  const auto decimal = [&](bool may_be_negative) {
    std::string text(may_be_negative ? rng() % 2 : 0, '-');
    text += std::to_string(1 + rng() % 999);
    text += 'e';
    text += std::to_string(-static_cast<int>(rng() % 4));
    return text;
  };
  int checked = 0;
  while (checked < 3000) {
    std::vector<std::pair<std::string, std::string>> typed{
        {"jHat", decimal(false)}, {"bHat", decimal(false)}, {"v", decimal(true)}};
    const bool half_widths = rng() % 2;
    const auto ordered_pair = [&](const char* lo, const char* hi, bool negative) {
      auto a = decimal(negative);
      auto b = decimal(negative);
      if (ref::exact_decimal(a) > ref::exact_decimal(b)) std::swap(a, b);
      typed.insert(typed.end(), {{lo, a}, {hi, b}});
    };
    if (half_widths) {
      typed.insert(typed.end(),
                   {{"rJ", decimal(false)}, {"rB", decimal(false)}, {"dMax", decimal(false)}});
    } else {
      ordered_pair("jMin", "jMax", false);
      ordered_pair("bMin", "bMax", false);
      ordered_pair("dMin", "dMax", true);
    }
    typed.push_back({rng() % 2 ? "aDes" : "torque", decimal(true)});

    IntervalParameterSet p;
    for (const auto& [key, text] : typed) ASSERT_TRUE(p.set(key, decimal_interval(text).value()));
    const auto b = certified_bounds(p);
    if (!b.ok()) continue;
    ++checked;
    const auto exact_of = [&](const char* key) -> std::optional<mpq_class> {
      for (const auto& [k, text] : typed) {
        if (k == key) return ref::exact_decimal(text);
      }
      return std::nullopt;
    };
    const ref::ExactParameters e{
        exact_of("jHat"), exact_of("bHat"), exact_of("rJ"),    exact_of("rB"),   exact_of("dMax"),
        exact_of("jMin"), exact_of("jMax"), exact_of("bMin"),  exact_of("bMax"), exact_of("dMin"),
        exact_of("v"),    exact_of("aDes"), exact_of("torque")};
    const ref::ExactBounds exact = ref::exact_bounds(e);
    ASSERT_EQ(ref::violation(b.value(), exact, false), "");
    // Each input interval is one ulp wide, so the slack in ulps of a grows
    // with the conditioning of N and J: sum of |terms| over |value|.
    const mpq_class j_min = half_widths ? mpq_class(*e.j_hat - *e.r_j) : *e.j_min;
    const mpq_class j_terms = half_widths ? mpq_class(*e.j_hat + *e.r_j) : *e.j_max;
    const mpq_class b_max = half_widths ? mpq_class(*e.b_hat + *e.r_b) : *e.b_max;
    const mpq_class t0 = e.a_des ? mpq_class(abs(*e.j_hat * *e.a_des)) : mpq_class(abs(*e.torque));
    mpq_class n_terms = t0 + abs(b_max * *e.velocity) + abs(*e.d_max);
    if (e.a_des) n_terms += abs(*e.b_hat * *e.velocity);
    if (e.d_min) n_terms += abs(*e.d_min);
    const mpq_class n_least = std::min(mpq_class(abs(exact.n_min)), mpq_class(abs(exact.n_max)));
    if (n_least == 0) continue;
    const double condition = mpq_class(n_terms / n_least + j_terms / j_min).get_d();
    const long slack = std::max(ulps_apart(b.value().acceleration.lo, floor_of(exact.a_min)),
                                ulps_apart(b.value().acceleration.hi, -floor_of(-exact.a_max)));
    EXPECT_LE(slack, 3 * condition + 1) << typed.back().second;
  }
}

TEST(CertifiedIntervals, RulesHoldForEveryValueInTheIntervals) {
  IntervalParameterSet p = IntervalParameterSet::points(lesson(1));
  p.set("jHat", decimal_interval("0.3").value());
  p.set("rJ", decimal_interval("0.3").value());
  // Set as intervals of doubles, a corner shows its doubles: here the lower one.
  EXPECT_EQ(certified_bounds(p).error(), "J_min = Jhat - rJ = 0.3 - 0.3 = 0 must be > 0");
  p.set("rJ", decimal_interval("0.29999999999999999999").value());  // shares 0.3's interval
  EXPECT_FALSE(certified_bounds(p).ok());
  p.set("rJ", Interval{0.2, 0.1});
  EXPECT_EQ(certified_bounds(p).error(), "rJ must be an interval with lo <= hi, got [0.2, 0.1]");
  EXPECT_EQ(certified_bounds(p).input_error().keys, std::vector<std::string>{"rJ"});
  EXPECT_FALSE(p.set("nonsense", 1.0));
}

TEST(CertifiedIntervals, MessagesShowTheTypedDecimalsAndTheExactValueTheyGive) {
  IntervalParameterSet p = IntervalParameterSet::points(lesson(1));
  ASSERT_FALSE(p.set_decimal("rJ", "1.2").has_value());
  EXPECT_EQ(certified_bounds(p).error(), "J_min = Jhat - rJ = 1 - 1.2 = -0.2 must be > 0");
  // The typed numbers give J_min = 1e-16 > 0, but 0.9999999999999999 is no
  // double, and the one above it, 1, gives J_min = 0.
  ASSERT_FALSE(p.set_decimal("rJ", "0.9999999999999999").has_value());
  const auto near_zero = certified_bounds(p);
  EXPECT_EQ(near_zero.error(),
            "J_min = Jhat - rJ = 1 - 0.9999999999999999 = 1e-16, but certified bounds must hold "
            "for the doubles next to the typed numbers too, which give J_min = Jhat - rJ = 1 - 1 "
            "= 0; J_min must be > 0");
  EXPECT_EQ(near_zero.input_error().keys, (std::vector<std::string>{"jHat", "rJ"}));
  ASSERT_FALSE(p.set_decimal("rJ", "0.2").has_value());
  const auto beyond = p.set_decimal("aDes", "-1e400");
  ASSERT_TRUE(beyond.has_value());
  EXPECT_EQ(beyond->text(),
            "aDes = -1e400 is beyond the largest number this lab can hold (about 1.8e308)");
  EXPECT_EQ(beyond->keys, std::vector<std::string>{"aDes"});
}

TEST(CertifiedIntervals, PointIntervalsAgreeWithThePlainRules) {
  ParameterSet p = lesson(1);
  p.r_b = 0.3;
  EXPECT_EQ(certified_bounds(IntervalParameterSet::points(p)).error(), resolve_case(p).error());
}

TEST(CertifiedSweep, EachPointIsTheCertifiedBound) {
  ParameterSet p = lesson(0);
  const auto band = certified_sweep_band(IntervalParameterSet::points(p), {-2, 2, 41});
  ASSERT_TRUE(band.ok()) << band.error();
  const auto plain = sweep_band(resolve_family(p).value(), 1, {-2, 2, 41});
  EXPECT_EQ(band.value().a_des, plain.value().a_des);
  EXPECT_TRUE(band.value().selected.empty());
  for (std::size_t i = 0; i < band.value().a_des.size(); ++i) {
    p.a_des = band.value().a_des[i];
    const CertifiedBounds b = certified(p);
    EXPECT_EQ(band.value().a_min[i], b.acceleration.lo);
    EXPECT_EQ(band.value().a_max[i], b.acceleration.hi);
    EXPECT_EQ(violation(p), "");
  }
  // The page's inputs are decimal intervals: there too each point is the
  // bound at its request, kinks included (the band holds them).
  IntervalParameterSet typed;
  for (const auto& [key, text] : {std::pair{"jHat", "1.2"},
                                  {"bHat", "0.2"},
                                  {"rJ", "0.3"},
                                  {"rB", "0.1"},
                                  {"dMax", "0.2"},
                                  {"v", "0.7"}}) {
    ASSERT_FALSE(typed.set_decimal(key, text).has_value());
  }
  const auto typed_band = certified_sweep_band(typed, {-2, 2, 41});
  ASSERT_TRUE(typed_band.ok()) << typed_band.error();
  EXPECT_GT(typed_band.value().a_des.size(), 41u);  // the kinks
  for (std::size_t i = 0; i < typed_band.value().a_des.size(); ++i) {
    IntervalParameterSet at = typed;
    at.set("aDes", typed_band.value().a_des[i]);
    const auto b = certified_bounds(at);
    ASSERT_TRUE(b.ok()) << b.error();
    EXPECT_EQ(typed_band.value().a_min[i], b.value().acceleration.lo) << i;
    EXPECT_EQ(typed_band.value().a_max[i], b.value().acceleration.hi) << i;
  }
  // A box of moderate magnitudes swept to a subnormal request (found by the
  // fuzzer): the products with a_des leave the range where the box's own
  // products need no checks, at that request only.
  ParameterSet moderate = ranges({0x1.4d4d4d4d4d4d4p+334, 0x1.4d4d4d4d8d4d4p+335},
                                 {0x1.4d4d4d4d4d4d4p+334, 0x1.4d4d4d4d4d4d4p+335},
                                 {-0x1.4d4d4d4d4d4d4p+334, 0}, -0x1.4d4d4d4d4d4d4p+334, 0);
  moderate.j_hat = 0x1.b27d4d4p-333;
  moderate.b_hat = 0x1.4d42b2b2b2b2bp+334;
  moderate.torque.reset();
  for (const double to : {0x0.0d4d4d4d4d4d4p-1022, 0x1p-1074, 1e-300, 1e300}) {
    const auto swept =
        certified_sweep_band(IntervalParameterSet::points(moderate), {-0x1.4d4dp+334, to, 5});
    ASSERT_TRUE(swept.ok()) << swept.error();
    for (std::size_t i = 0; i < swept.value().a_des.size(); ++i) {
      ParameterSet at = moderate;
      at.a_des = swept.value().a_des[i];
      const CertifiedBounds b = certified(at);
      EXPECT_EQ(swept.value().a_min[i], b.acceleration.lo) << to << " " << i;
      EXPECT_EQ(swept.value().a_max[i], b.acceleration.hi) << to << " " << i;
      EXPECT_EQ(violation(at), "") << to << " " << i;
    }
  }
  IntervalParameterSet with_torque = IntervalParameterSet::points(lesson(0));
  with_torque.set("torque", 1.0);
  EXPECT_EQ(certified_sweep_band(with_torque, {-2, 2, 41}).error(),
            "give either aDes or torque, not both");
}

// J_min = 1 - 0.9999999999999998 is about 2.2e-16, so at |a_des| near 1e300
// the exact band leaves the doubles: the plain band cannot be drawn there,
// but the certified one is still each request's certified bound, an infinity
// on the outer side, as certified_bounds gives it.
TEST(CertifiedSweep, ABandBeyondTheDoublesIsStillEnclosed) {
  ParameterSet p = lesson(0);
  p.r_j = 0.9999999999999998;
  const SweepRange range{-1e300, 1e300, 5};
  EXPECT_EQ(sweep_band(resolve_family(p).value(), 1, range).error(),
            "the band at a_des = -1e+300: a_min = N_min/J_min = -1e+300/2e-16 is beyond the "
            "largest number this lab can hold (about 1.8e308)");
  const JointModel selected{1.5, 0.2, 0};
  const auto band = certified_sweep_band(IntervalParameterSet::points(p), range, selected);
  ASSERT_TRUE(band.ok()) << band.error();
  EXPECT_EQ(band.value().a_min.front(), -kInf);
  EXPECT_EQ(band.value().a_max.back(), kInf);
  for (std::size_t i = 0; i < band.value().a_des.size(); ++i) {
    p.a_des = band.value().a_des[i];
    const CertifiedBounds b = certified(p);
    EXPECT_EQ(band.value().a_min[i], b.acceleration.lo) << i;
    EXPECT_EQ(band.value().a_max[i], b.acceleration.hi) << i;
    EXPECT_EQ(band.value().nominal[i], p.a_des.value());
    EXPECT_TRUE(std::isfinite(band.value().selected[i]));
  }
  // A selected model's line is a value: beyond the doubles it cannot be drawn.
  EXPECT_EQ(certified_sweep_band(IntervalParameterSet::points(p), range, JointModel{1e-300, 0, 0})
                .error(),
            "the band at a_des = -1e+300: the selected model's acceleration is beyond the largest "
            "number this lab can hold (about 1.8e308)");
}

}  // namespace
}  // namespace accel
