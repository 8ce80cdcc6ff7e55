// A number given as text: a command-line flag, a CSV field, a JSON number.
// Every such text is read the same way, as its nearest double, in plain mode.
#pragma once

#include <charconv>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace accel::cli {

struct TextNumber {
  double value;
  // A nonzero decimal closer to 0 than any double (1e-400): refused rather
  // than read as 0, which would silently drop it.
  bool underflows;
};

// The whole text as the nearest double (std::from_chars, which also reads
// "inf" and "nan": the core names those), or nothing. Beyond DBL_MAX it is
// an infinity, which the core refuses as beyond the largest number.
inline std::optional<TextNumber> number(std::string_view text) {
  double value = 0;
  const auto parsed = std::from_chars(text.data(), text.data() + text.size(), value);
  if (parsed.ptr != text.data() + text.size()) return std::nullopt;
  if (parsed.ec == std::errc::result_out_of_range) {
    // From from_chars only for overflow and for rounding to zero.
    value = std::strtod(std::string(text).c_str(), nullptr);
    return TextNumber{value, value == 0};
  }
  if (parsed.ec != std::errc{}) return std::nullopt;
  return TextNumber{value, false};
}

// The message for an underflowing text, named as the reader knows it.
inline std::string underflow_message(std::string_view name, std::string_view text) {
  std::string message(name);
  message.append(" = ").append(text).append(
      " is closer to 0 than the smallest number this lab can hold (about 4.9e-324); give 0 or "
      "a larger number");
  return message;
}

}  // namespace accel::cli
