// A strict reader for the flat JSON objects of --batch lines:
// {"key": number | true | false | "text", ...}. Nested values are rejected.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "accel/result.hpp"

namespace accel::cli {

using JsonScalar = std::variant<double, bool, std::string>;

struct JsonField {
  std::string key;
  JsonScalar value;
};

Result<std::vector<JsonField>> parse_flat_object(std::string_view text);

}  // namespace accel::cli
