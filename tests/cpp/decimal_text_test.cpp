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

TEST(DecimalInterval, ExponentsAtTheEdgesOfTheDoubleRange) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 5'000; ++i) {
    std::string text(rng() % 2, '-');
    const int digits = 1 + static_cast<int>(rng() % 40);
    for (int d = 0; d < digits; ++d) text += static_cast<char>('1' + rng() % 9);
    const int edge = rng() % 2 ? 308 : -324;
    text += 'e' + std::to_string(edge - digits + 1 + static_cast<int>(rng() % 7) - 3);
    expect_tightest_around(text);
  }
}

// The exact decimal of a rational with a power-of-two denominator.
std::string decimal_text_of(const mpq_class& q) {
  mpz_class n = q.get_num();
  const mpz_class d = q.get_den();
  int shift = 0;
  for (mpz_class one = 1; (one << shift) < d; ++shift) {
  }
  mpz_class five;
  mpz_ui_pow_ui(five.get_mpz_t(), 5, static_cast<unsigned long>(shift));
  n *= five;
  return n.get_str() + "e-" + std::to_string(shift);
}

TEST(DecimalInterval, DigitsFarBeyondADoublesDecideOnlyBySign) {
  // The midpoints between neighbouring doubles, then a hair above and below
  // them at the 2000th digit: only the sticky tail tells the sides apart.
  for (const double x : {1.0, 0.1, 1e-310, 5e-324, 1.7976931348623155e308, 123456.789}) {
    const double next = std::nextafter(x, kInf);
    const mpq_class middle = (mpq_class(x) + mpq_class(next)) / 2;
    const std::string exact = decimal_text_of(middle);
    const auto e = exact.find('e');
    const std::string digits = exact.substr(0, e);
    const long long exponent = std::stoll(exact.substr(e + 1));
    const auto pad = static_cast<long long>(2000 - digits.size());
    const std::string padding(static_cast<std::size_t>(pad - 1), '0');
    const std::string above = digits + padding + "1e" + std::to_string(exponent - pad);
    const std::string below_digits = mpz_class(mpz_class(digits) - 1).get_str();
    const std::string below = below_digits + std::string(static_cast<std::size_t>(pad), '9') + "e" +
                              std::to_string(exponent - pad);
    for (const std::string& text : {exact, above, below}) {
      expect_tightest_around(text);
      expect_tightest_around("-" + text);
    }
  }
}

TEST(DecimalInterval, ExtremeExponentsAreDecidedWithoutExpandingThem) {
  EXPECT_EQ(decimal_interval("1e309").value().lo, kMax);
  EXPECT_EQ(decimal_interval("1e309").value().hi, kInf);
  EXPECT_EQ(decimal_interval("9.99e-325").value().lo, 0);
  EXPECT_EQ(decimal_interval("9.99e-325").value().hi, kTiny);
  const std::string many_digits(5000, '7');
  EXPECT_EQ(decimal_interval(many_digits + "e-100000").value().hi, kTiny);
  EXPECT_EQ(decimal_interval(many_digits + "e100000").value().lo, kMax);
  expect_tightest_around(many_digits + "e-5300");
  expect_tightest_around("0." + std::string(400, '0') + many_digits);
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

// down <= x < down + 10^(E-k) and up - 10^(E-k) < x <= up in scientific
// notation, E each text's own exponent, all exact.
void expect_scientific_outward(double x, int k) {
  const auto unit = [k](const std::string& text) {
    const long e = std::stol(text.substr(text.find('e') + 1)) - k;
    mpz_class power;
    mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(e)));
    return e >= 0 ? mpq_class(power) : mpq_class(1, power);
  };
  const mpq_class exact(x);
  const std::string down = format_down(x, k, Notation::scientific);
  const std::string up = format_up(x, k, Notation::scientific);
  EXPECT_TRUE(ref::exact_decimal(down) <= exact && exact < ref::exact_decimal(down) + unit(down))
      << x << " down " << down;
  EXPECT_TRUE(ref::exact_decimal(up) - unit(up) < exact && exact <= ref::exact_decimal(up))
      << x << " up " << up;
}

TEST(FormatScientific, RoundsDownUpAndToNearest) {
  EXPECT_EQ(format_down(1e300, 6, Notation::scientific), "1.000000e+300");
  EXPECT_EQ(format_up(1e300, 6, Notation::scientific), "1.000001e+300");
  EXPECT_EQ(format_down(-1e300, 6, Notation::scientific), "-1.000001e+300");
  EXPECT_EQ(format_nearest(-1e300, 6, Notation::scientific), "-1.000000e+300");
  EXPECT_EQ(format_up(999999.9999999, 6, Notation::scientific), "1.000000e+06");
  EXPECT_EQ(format_nearest(3.2e-5, 6, Notation::scientific), "3.200000e-05");
  EXPECT_EQ(format_down(kTiny, 2, Notation::scientific), "4.94e-324");
  EXPECT_EQ(format_nearest(0.0, 6, Notation::scientific), "0.000000e+00");
  EXPECT_EQ(format_nearest(0.5, 0), "1");  // half away from zero
  EXPECT_EQ(format_nearest(-0.5, 0), "-1");
  EXPECT_EQ(format_nearest(1.6249999999999998, 6), "1.625000");
  EXPECT_EQ(format_nearest(-1e-10, 3), "0.000");
}

TEST(FormatScientific, RandomDoublesAtManyPrecisions) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 20'000; ++i) {
    double x = 0;
    do {
      x = std::bit_cast<double>(rng());
    } while (!std::isfinite(x) || x == 0);
    expect_scientific_outward(x, static_cast<int>(rng() % 18));
  }
}

TEST(NotationFor, ScientificBeyondAMillionAndBelowATenThousandthAwayFromZero) {
  EXPECT_EQ(notation_for({1e6, 1e6}), Notation::scientific);
  EXPECT_EQ(notation_for({-2e300, -1e300}), Notation::scientific);
  EXPECT_EQ(notation_for({999999.99, 999999.99}), Notation::fixed);
  EXPECT_EQ(notation_for({9.9e-5, 9.9e-5}), Notation::scientific);
  EXPECT_EQ(notation_for({1e-4, 2e-4}), Notation::fixed);
  // Around zero, as at a kink, tiny ends are rounding noise: fixed.
  EXPECT_EQ(notation_for({-8.673617379884037e-17, 3.469446951953615e-17}), Notation::fixed);
  EXPECT_EQ(notation_for({0, 0}), Notation::fixed);
}

TEST(FormatEnclosure, TheDigitsOnceWhereBothEndsRoundToThem) {
  // The default case's certified torque, the exact 1.2.
  const EnclosureText torque = format_enclosure({1.2, 1.2000000000000002}, 6);
  EXPECT_EQ(torque.digits, "1.200000");
  EXPECT_EQ(torque.lo, "1.199999");
  EXPECT_EQ(torque.hi, "1.200001");
  EXPECT_EQ(format_enclosure({1.6249999999999998, 1.6250000000000002}, 6).digits, "1.625000");
  EXPECT_EQ(format_enclosure({0.5833333333333333, 0.5833333333333334}, 6).digits, "0.583333");
  // A zero crossing's candidate, exactly 0 for the decimals typed.
  const EnclosureText zero = format_enclosure({-8.673617379884037e-17, 3.469446951953615e-17}, 6);
  EXPECT_EQ(zero.digits, "0.000000");
  EXPECT_EQ(zero.lo, "-0.000001");
  EXPECT_EQ(zero.hi, "0.000001");
  // A torque from Jhat = 1e300: bounded width.
  const EnclosureText huge = format_enclosure({9.999999999999999e299, 1.0000000000000002e300}, 6);
  EXPECT_EQ(huge.digits, "1.000000e+300");
  EXPECT_EQ(huge.lo, "9.999999e+299");
  EXPECT_EQ(huge.hi, "1.000001e+300");
  // Ends that round apart: no digits, only the enclosure.
  const EnclosureText wide = format_enclosure({0.1, 0.3}, 6);
  EXPECT_FALSE(wide.digits.has_value());
  EXPECT_EQ(wide.lo, "0.100000");
  EXPECT_EQ(wide.hi, "0.300000");
  EXPECT_FALSE(format_enclosure({kMax, kInf}, 6).digits.has_value());
  EXPECT_EQ(format_outward({kMax, kInf}, 6), "[1.797693e+308, inf]");
}

}  // namespace
}  // namespace accel
