// The WebAssembly build formats numbers without std::to_chars; its text must
// be the native text exactly, or messages and JSON differ between the two.
#include "accel/number_text.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace accel {
namespace {

void expect_same_text(double value) {
  ASSERT_EQ(shortest_text_without_to_chars(value), shortest_text(value)) << std::hexfloat << value;
}

TEST(NumberText, SpecialValues) {
  for (const double value : {0.0, -0.0, 1.0, -1.0, 0.1, 0.2, 1.2, 100.0, 1e21, 1e22, 123456789012.0,
                             5e-324, 2.2250738585072014e-308, std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), 0.7 / 1.2, 1.3 / 0.8}) {
    expect_same_text(value);
  }
  EXPECT_EQ(shortest_text_without_to_chars(-0.09999999999999998), "-0.09999999999999998");
  EXPECT_EQ(shortest_text_without_to_chars(std::nan("")), "nan");
}

TEST(NumberText, RandomBitPatternsAndPowersOfTwo) {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 50000; ++i) {
    const double value = std::bit_cast<double>(rng());
    if (!std::isnan(value)) expect_same_text(value);
  }
  for (int e = -1074; e <= 1023; ++e) {
    const double power = std::ldexp(1.0, e);
    expect_same_text(power);
    expect_same_text(std::nextafter(power, 0.0));
    expect_same_text(std::nextafter(power, INFINITY));
  }
}

TEST(NumberText, ShortDecimalsAndTheirNeighbours) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> digits(0, 999999), exponent(-30, 30);
  for (int i = 0; i < 20000; ++i) {
    const double value = digits(rng) * std::pow(10.0, exponent(rng));
    expect_same_text(value);
    expect_same_text(std::nextafter(value, INFINITY));
    expect_same_text(-std::nextafter(value, 0.0));
  }
}

}  // namespace
}  // namespace accel
