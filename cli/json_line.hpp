// A strict reader for the flat JSON objects of --batch lines:
// {"key": number | true | false | "text", ...}. Nested values are rejected.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "accel/result.hpp"

namespace accel::cli {

// A number as read (number.hpp), and its text in the line for messages.
struct JsonNumber {
  double value;
  bool underflows;
  std::string_view text;
};

// Numbers and strings point into the line they were read from.
using JsonScalar = std::variant<JsonNumber, bool, std::string>;

struct JsonField {
  std::string key;
  JsonScalar value;
};

Result<std::vector<JsonField>> parse_flat_object(std::string_view text);

}  // namespace accel::cli
