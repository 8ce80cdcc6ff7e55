// A number given as text on the command line or in a CSV field.
#pragma once

#include <charconv>
#include <optional>
#include <string_view>

namespace accel::cli {

// The whole text as the nearest double (std::from_chars, which also reads
// "inf" and "nan": the core names those as not finite), or nothing.
inline std::optional<double> number(std::string_view text) {
  double value = 0;
  const auto parsed = std::from_chars(text.data(), text.data() + text.size(), value);
  if (parsed.ec != std::errc{} || parsed.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace accel::cli
