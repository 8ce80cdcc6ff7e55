// Decimal input intervals and outward formatting against exact rationals.
#include "accel/decimal_text.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "exact_reference.hpp"

namespace accel {
namespace {

namespace ref = reference;
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();

void expect_tightest_around(std::string_view text) {
  const auto interval = decimal_interval(text);
  ASSERT_TRUE(interval.ok()) << text;
  const mpq_class x = ref::exact_decimal(text);
  const Interval i = interval.value();
  EXPECT_TRUE(ref::is_floor(i.lo, x)) << text << " lo " << i.lo;
  EXPECT_TRUE(ref::is_ceil(i.hi, x)) << text << " hi " << i.hi;
}

TEST(DecimalInterval, AcceptsDecimalsOnly) {
  for (const char* good : {"0", "-0", "+2", "0.2", ".5", "5.", "1e5", "1E-5", "-1.5e+3", "007"}) {
    EXPECT_TRUE(decimal_interval(good).ok()) << good;
  }
  for (const char* bad : {"", ".", "-", "e5", "1e", "1e+", "1.2.3", " 1", "1 ", "inf", "nan",
                          "0x1p3", "1,5", "--1"}) {
    EXPECT_FALSE(decimal_interval(bad).ok()) << bad;
  }
  EXPECT_EQ(decimal_interval("0.2x").error(),
            "expected a decimal number such as 0.2 or -1.5e-3, got \"0.2x\"");
}

TEST(DecimalInterval, PointForADoubleAndAdjacentDoublesOtherwise) {
  EXPECT_EQ(decimal_interval("0.5").value().lo, 0.5);
  EXPECT_EQ(decimal_interval("0.5").value().hi, 0.5);
  const Interval tenth = decimal_interval("0.1").value();
  EXPECT_EQ(tenth.hi, 0.1);  // the double 0.1 lies above one tenth
  EXPECT_EQ(tenth.lo, std::nextafter(0.1, 0.0));
  for (const char* text : {"0.2", "-0.2", "1.3", "0.7", "123456789012345678901234567890",
                           "2.2250738585072011e-308", "1.7976931348623157e308"}) {
    expect_tightest_around(text);
  }
}

TEST(DecimalInterval, BeyondTheDoubleRange) {
  EXPECT_EQ(decimal_interval("1e400").value().lo, kMax);
  EXPECT_EQ(decimal_interval("1e400").value().hi, kInf);
  EXPECT_EQ(decimal_interval("-1e400").value().lo, -kInf);
  EXPECT_EQ(decimal_interval("-1e400").value().hi, -kMax);
  EXPECT_EQ(decimal_interval("1e-400").value().lo, 0);
  EXPECT_EQ(decimal_interval("1e-400").value().hi, kTiny);
  EXPECT_EQ(decimal_interval("-1e-400").value().lo, -kTiny);
  EXPECT_EQ(decimal_interval("-1e-400").value().hi, 0);
  EXPECT_EQ(decimal_interval("1e-99999999999999999999").value().hi, kTiny);
  EXPECT_EQ(decimal_interval("1e99999999999999999999").value().hi, kInf);
  // Just above DBL_MAX, and exactly half the smallest subnormal.
  expect_tightest_around("1.79769313486231570815e308");
  expect_tightest_around("2.4703282292062327208828439643411068618252990130716238221279284125e-324");
}

TEST(DecimalInterval, RandomDecimalsGetTheirTightestInterval) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20'000; ++i) {
    std::string text(rng() % 2, '-');
    const int digits = 1 + static_cast<int>(rng() % 25);
    for (int d = 0; d < digits; ++d) text += static_cast<char>('0' + rng() % 10);
    if (rng() % 2) text.insert(text.size() - rng() % digits, 1, '.');
    text += 'e';
    text += std::to_string(static_cast<int>(rng() % 680) - 350);
    expect_tightest_around(text);
  }
}

// down <= x < down + 10^-k and up - 10^-k < x <= up, all exact.
void expect_outward(double x, int k) {
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(k));
  const mpq_class unit(1, scale);
  const mpq_class exact(x);
  const mpq_class down = ref::exact_decimal(format_down(x, k));
  const mpq_class up = ref::exact_decimal(format_up(x, k));
  EXPECT_TRUE(down <= exact && exact < down + unit) << x << " down " << format_down(x, k);
  EXPECT_TRUE(up - unit < exact && exact <= up) << x << " up " << format_up(x, k);
}

TEST(FormatOutward, RoundsDownAndUpExactly) {
  EXPECT_EQ(format_outward({0.58333333333333326, 1.6250000000000002}, 6), "[0.583333, 1.625001]");
  EXPECT_EQ(format_outward({1.625, 1.625}, 6), "[1.625000, 1.625000]");
  EXPECT_EQ(format_outward({-1e-10, 1e-10}, 6), "[-0.000001, 0.000001]");
  EXPECT_EQ(format_outward({-0.0, 0.0}, 2), "[0.00, 0.00]");
  EXPECT_EQ(format_outward({0.1, 0.1}, 0), "[0, 1]");
  EXPECT_EQ(format_outward({-kInf, kInf}, 3), "[-inf, inf]");
  EXPECT_EQ(format_up(-1e-10, 3), "0.000");  // no "-0.000"
  EXPECT_EQ(format_down(0.1, 20), "0.10000000000000000555");
  EXPECT_EQ(format_up(0.1, 20), "0.10000000000000000556");
  EXPECT_EQ(format_up(9.9996, 3), "10.000");
}

TEST(FormatOutward, RandomDoublesAtManyPrecisions) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 20'000; ++i) {
    double x = 0;
    do {
      x = std::bit_cast<double>(rng());
    } while (!std::isfinite(x) || std::fabs(x) > 1e30);
    expect_outward(x, static_cast<int>(rng() % 25));
  }
  for (const double x : {kTiny, -kTiny, 0.5, -2.5, 1e22, -1e-300}) expect_outward(x, 7);
}

}  // namespace
}  // namespace accel
