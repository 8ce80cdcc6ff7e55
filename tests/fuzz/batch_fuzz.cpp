// libFuzzer target (scripts/fuzz.sh) for the input side under ASan and UBSan:
// the first byte picks a mode. Even: the rest is a --batch line, whose
// answer must be one line of valid JSON, an error with its keys or a well-formed result
// (plain or certified; 2 mod 4 answers as after --certified --batch).
// Otherwise the rest is doubles fed to the core's validation and bounds,
// whose results must be finite and ordered whenever they are accepted.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "../cpp/answer_json.hpp"
#include "accel/bounds.hpp"
#include "batch.hpp"

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "batch_fuzz: %s\n", what.c_str());
  std::abort();
}

void check_batch_line(std::string_view line, bool certified) {
  const std::string answer = accel::cli::batch_answer(line, certified);
  if (answer.find('\n') != std::string::npos) fail("an answer spans lines: " + answer);
  const auto json = accel::testing::parse_answer(answer);
  if (!json.is_object()) fail("an answer is not a JSON object: " + answer);
  if (json.contains("error")) {
    // {"error": message, "keys": [parameter keys]}
    const auto& keys = json.value("keys", nlohmann::json());
    const bool strings =
        keys.is_array() &&
        std::all_of(keys.begin(), keys.end(), [](const auto& k) { return k.is_string(); });
    if (!json["error"].is_string() || !strings || json.size() != 2) {
      fail("a malformed error: " + answer);
    }
    return;
  }
  const auto& a = json["acceleration"];
  const auto& n = json["numerator"];
  const auto& torque = json["torque"];
  // A certified answer has a torque interval and says whether it is tightest.
  const bool interval =
      torque.is_array() && json.contains("tightest") && json["tightest"].is_boolean();
  if (!a.is_array() || !n.is_array() || !(accel::testing::is_number(torque) || interval)) {
    fail("no result: " + answer);
  }
  const auto ordered_pair = [](const nlohmann::json& pair) {
    return pair.size() == 2 && accel::testing::is_number(pair[0]) &&
           accel::testing::is_number(pair[1]) &&
           accel::testing::number_of(pair[0]) <= accel::testing::number_of(pair[1]);
  };
  if (!ordered_pair(a) || !ordered_pair(n) || (interval && !ordered_pair(torque))) {
    fail("an unordered interval: " + answer);
  }
}

class Doubles {
 public:
  Doubles(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  double next() {
    double x = 0;
    if (size_ >= sizeof x) {
      std::memcpy(&x, data_, sizeof x);
      data_ += sizeof x;
      size_ -= sizeof x;
    }
    return x;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
};

bool ordered(accel::Interval range) {
  return std::isfinite(range.lo) && std::isfinite(range.hi) && range.lo <= range.hi;
}

void check_core(Doubles in) {
  const auto family =
      accel::family_from_half_widths({in.next(), in.next(), in.next(), in.next(), in.next()});
  if (!family.ok()) return;
  const accel::ModelFamily& f = family.value();
  if (!ordered(f.inertia) || !(f.inertia.lo > 0) || !ordered(f.damping) || !(f.damping.lo >= 0)) {
    fail("an accepted family breaks its rules");
  }
  const double v = in.next();
  const auto command = accel::nominal_command(f, v, in.next());
  if (command.ok()) {
    const auto bounds = accel::acceleration_bounds(f, command.value());
    if (bounds.ok() &&
        (!ordered(bounds.value().acceleration) || !ordered(bounds.value().numerator) ||
         !std::isfinite(*bounds.value().worst_error))) {
      fail("accepted bounds are not finite and ordered");
    }
  }
  const auto model = accel::model_at(f, {in.next(), in.next(), in.next()});
  if (model.ok() && command.ok()) {
    const auto response = accel::model_response(f, command.value(), model.value());
    if (response.ok() && !response.value().inside_box.all()) fail("a position left the box");
  }
  const double raw_points = in.next();
  const int points =
      std::isfinite(raw_points) ? static_cast<int>(std::fabs(std::fmod(raw_points, 64.0))) : 2;
  const auto band = accel::sweep_band(f, v, {in.next(), in.next(), points});
  if (band.ok()) {
    const accel::Band& b = band.value();
    for (std::size_t i = 0; i < b.a_des.size(); ++i) {
      if (!(b.a_min[i] <= b.a_max[i]) || (i > 0 && !(b.a_des[i - 1] < b.a_des[i]))) {
        fail("an accepted sweep is not ordered");
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  if (data[0] % 2 == 0) {
    check_batch_line({reinterpret_cast<const char*>(data + 1), size - 1}, data[0] % 4 == 2);
  } else {
    check_core({data + 1, size - 1});
  }
  return 0;
}
