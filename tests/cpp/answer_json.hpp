// Reading the CLI's JSON answers back, infinities included: the CLI writes an
// infinity as 1e999 (JSON has none), which nlohmann::json refuses to parse.
// Shared by the CLI tests and the batch fuzz target.
#pragma once

#include <cstddef>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "accel/bounds.hpp"

namespace accel::testing {

// The answer with each number 1e999 read as the string "inf" (or "-inf"),
// for number_of to take back; a discarded value if it is not JSON. Strings
// (an error may quote a key) are left alone.
inline nlohmann::json parse_answer(const std::string& line) {
  std::string text;
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_string) {
      text += c;
      if (c == '\\' && i + 1 < line.size()) {
        text += line[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    in_string = c == '"';
    const bool negative = c == '-';
    if (line.compare(i + negative, 5, "1e999") == 0) {
      text += negative ? "\"-inf\"" : "\"inf\"";
      i += negative + 4;
      continue;
    }
    text += c;
  }
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

inline bool is_number(const nlohmann::json& value) {
  return value.is_number() || value == "inf" || value == "-inf";
}

inline double number_of(const nlohmann::json& value) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (value.is_string()) return value.get<std::string>() == "inf" ? kInf : -kInf;
  return value.get<double>();
}

inline Interval interval_of(const nlohmann::json& value) {
  return {number_of(value.at(0)), number_of(value.at(1))};
}

}  // namespace accel::testing
