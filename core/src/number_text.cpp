#include "accel/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

namespace accel {

namespace {

// digits[0].digits[1...] times 10^exponent, no trailing zeros.
struct Decimal {
  std::string digits;
  int exponent;
};

bool reads_back(const Decimal& decimal, double value) {
  const int scale = decimal.exponent - static_cast<int>(decimal.digits.size()) + 1;
  const std::string text = decimal.digits + "e" + std::to_string(scale);
  return std::strtod(text.c_str(), nullptr) == value;
}

// The next decimal up with as many digits, or nothing if it needs one more.
std::optional<Decimal> next_up(Decimal decimal) {
  for (auto digit = decimal.digits.rbegin(); digit != decimal.digits.rend(); ++digit) {
    if (*digit != '9') {
      ++*digit;
      return decimal;
    }
    *digit = '0';
  }
  return std::nullopt;
}

Decimal without_trailing_zeros(Decimal decimal) {
  decimal.digits.erase(decimal.digits.find_last_not_of('0') + 1);
  return decimal;
}

// For a finite magnitude > 0; printf's %.*e rounds correctly, strtod too.
Decimal shortest_decimal(double magnitude) {
  for (int precision = 0;; ++precision) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*e", precision, magnitude);
    const std::string printed = text;
    const std::size_t e = printed.find('e');
    const Decimal closest{printed.substr(0, 1) + (precision > 0 ? printed.substr(2, e - 2) : ""),
                          std::atoi(text + e + 1)};
    if (reads_back(closest, magnitude)) return without_trailing_zeros(closest);
    // At a power of two the gap below is half the gap above, so the closest
    // decimal can fall short while the next one up reads back. (An all-nines
    // decimal's next one up has fewer digits and was tried before.)
    const auto up = next_up(closest);
    if (up && reads_back(*up, magnitude)) return without_trailing_zeros(*up);
  }
}

std::string scientific(const Decimal& d) {
  char exponent[8];
  std::snprintf(exponent, sizeof exponent, "e%+03d", d.exponent);
  std::string text = d.digits.substr(0, 1);
  if (d.digits.size() > 1) text.append(".").append(d.digits, 1);
  return text.append(exponent);
}

// Every fixed form of an integer part has the same length, so the closest
// one is the exact integer, which %.0f prints.
std::string fixed(const Decimal& d, double magnitude) {
  const int digits = static_cast<int>(d.digits.size());
  if (d.exponent < 0) return std::string("0.").append(-d.exponent - 1, '0').append(d.digits);
  if (d.exponent + 1 < digits) {
    const auto point = static_cast<std::size_t>(d.exponent + 1);
    return d.digits.substr(0, point).append(".").append(d.digits, point);
  }
  char text[320];
  std::snprintf(text, sizeof text, "%.0f", magnitude);
  return text;
}

}  // namespace

std::string shortest_text_without_to_chars(double value) {
  std::string text = std::signbit(value) ? "-" : "";
  if (std::isnan(value)) return text.append("nan");
  if (std::isinf(value)) return text.append("inf");
  if (value == 0) return text.append("0");
  const double magnitude = std::abs(value);
  const Decimal decimal = shortest_decimal(magnitude);
  const std::string in_fixed = fixed(decimal, magnitude);
  const std::string in_scientific = scientific(decimal);
  return text.append(in_fixed.size() <= in_scientific.size() ? in_fixed : in_scientific);
}

std::string shortest_text(double value) {
#if defined(__cpp_lib_to_chars)
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return {buffer, end};
#else
  return shortest_text_without_to_chars(value);
#endif
}

}  // namespace accel
