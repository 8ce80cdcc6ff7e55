// Compact JSON text with numbers in shortest round-trip form (an infinity as
// 1e999 or -1e999, which JSON readers take back as infinity).
#pragma once

#include <string>
#include <string_view>

#include "accel/bounds.hpp"

namespace accel::cli {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);
  JsonWriter& number(double value);
  JsonWriter& boolean(bool value);
  JsonWriter& text(std::string_view value);
  JsonWriter& interval(Interval value);  // [lo, hi]

  [[nodiscard]] const std::string& str() const { return out_; }

 private:
  void separate();
  JsonWriter& open(char bracket);
  JsonWriter& close(char bracket);

  std::string out_;
  bool needs_comma_ = false;
};

}  // namespace accel::cli
