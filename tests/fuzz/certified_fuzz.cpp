// libFuzzer target (scripts/fuzz.sh): arbitrary bytes as doubles for a
// parameter set, or as a decimal text. A certified bound must enclose the
// exact rational answer, and be tightest where it claims to be; a certified
// band's points must be those bounds; a decimal interval must be the
// tightest around the decimal. Any violation aborts.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "../cpp/beyond_box_reference.hpp"
#include "../cpp/exact_reference.hpp"
#include "accel/beyond_box.hpp"
#include "accel/certified.hpp"
#include "accel/decimal_text.hpp"

namespace {

namespace ref = accel::reference;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "certified_fuzz: %s\n", what.c_str());
  std::abort();
}

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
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

// A box and a velocity from the bytes, without the command.
accel::ParameterSet box_of(bool half_widths, Bytes& bytes) {
  accel::ParameterSet p;
  // Magnitudes where the rules need them, so that most inputs are accepted.
  const auto positive = [&] { return std::fabs(bytes.next()); };
  p.j_hat = positive();
  p.b_hat = positive();
  if (half_widths) {
    p.r_j = positive();
    p.r_b = positive();
    p.d_max = positive();
  } else {
    p.j_min = positive();
    p.j_max = *p.j_min + positive();
    p.b_min = positive();
    p.b_max = *p.b_min + positive();
    p.d_min = bytes.next();
    p.d_max = *p.d_min + positive();
  }
  p.velocity = bytes.next();
  return p;
}

void check_bounds(bool half_widths, bool nominal, Bytes bytes) {
  accel::ParameterSet p = box_of(half_widths, bytes);
  (nominal ? p.a_des : p.torque) = bytes.next();

  const auto result = certified_bounds(accel::IntervalParameterSet::points(p));
  if (!result.ok()) return;
  const auto wrong =
      ref::violation(result.value(), ref::exact_bounds(ref::exact_parameters(p)), true);
  if (!wrong.empty()) fail(wrong);
}

// Each point of a certified band is certified_bounds at its request, bit for
// bit (zeros' signs included).
void check_band(bool half_widths, Bytes bytes) {
  accel::ParameterSet p = box_of(half_widths, bytes);
  const double from = bytes.next();
  const double to = bytes.next();
  const double count = bytes.next();  // 2 to 41 points
  const int points =
      2 + (std::isfinite(count) ? static_cast<int>(std::fmod(std::fabs(count), 40)) : 0);
  const auto band =
      certified_sweep_band(accel::IntervalParameterSet::points(p), {from, to, points});
  if (!band.ok()) return;
  const auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  const accel::Band& b = band.value();
  for (std::size_t i = 0; i < b.a_des.size(); ++i) {
    p.a_des = b.a_des[i];
    const auto at = certified_bounds(accel::IntervalParameterSet::points(p));
    // A request whose torque overflows a double has no bounds of its own,
    // while the band, which never forms the torque, still encloses it.
    if (!at.ok()) continue;
    if (!same(at.value().acceleration.lo, b.a_min[i]) ||
        !same(at.value().acceleration.hi, b.a_max[i])) {
      fail("band point " + std::to_string(i) + " differs from certified_bounds at its request");
    }
  }
}

void check_decimal(std::string_view text) {
  const auto interval = accel::decimal_interval(text);
  if (!interval.ok()) return;
  // Keep the exact reference small: 10^|exponent| with a bounded exponent.
  const auto e = text.find_first_of("eE");
  if (text.size() > 400 || (e != std::string_view::npos && text.size() - e > 5)) return;
  const mpq_class x = ref::exact_decimal(text);
  if (!ref::is_floor(interval.value().lo, x) || !ref::is_ceil(interval.value().hi, x)) {
    fail("decimal_interval(" + std::string(text) + ") is not the tightest interval");
  }
}

}  // namespace

// Beyond the box (mode byte 16): every key from the bytes, the forms and the
// framing chosen by the next byte; accepted inputs must give the exact pieces,
// each end the tightest double.
void check_beyond_box(std::uint8_t forms, Bytes bytes) {
  accel::BeyondBoxParameters p;
  const auto positive = [&] { return std::fabs(bytes.next()); };
  p.j_hat = positive();
  p.b_hat = positive();
  if (forms & 1) {
    p.pct_j = positive();
  } else {
    p.r_j = positive();
  }
  if (forms & 2) {
    p.b_min = positive();
    p.b_max = *p.b_min + positive();
  } else {
    p.pct_b = positive();
  }
  p.d_max = positive();
  if (forms & 4) p.d_min = -positive();
  p.fc_min = positive();
  p.fc_max = *p.fc_min + positive();
  p.fc_hat = positive();
  p.v_err = positive();
  (forms & 8 ? p.v_measured : p.velocity) = bytes.next();
  (forms & 16 ? p.torque : p.a_des) = bytes.next();
  const auto b = accel::certified_beyond_box_bounds(accel::IntervalBeyondBoxParameters::points(p));
  if (!b.ok()) return;
  const ref::ExactBeyondBox e = ref::exact_beyond_box(p);
  if (b.value().pieces.size() != e.pieces.size()) fail("beyond the box: the number of pieces");
  for (std::size_t i = 0; i < e.pieces.size(); ++i) {
    if (!ref::is_floor(b.value().pieces[i].lo, e.pieces[i].lo) ||
        !ref::is_ceil(b.value().pieces[i].hi, e.pieces[i].hi)) {
      fail("beyond the box: piece " + std::to_string(i) + " is not the tightest enclosure");
    }
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  if (mode & 16) {
    if (size < 2) return 0;
    check_beyond_box(data[1], Bytes(data + 2, size - 2));
  } else if (mode & 4) {
    check_decimal({reinterpret_cast<const char*>(data + 1), size - 1});
  } else if (mode & 8) {
    check_band(mode & 1, Bytes(data + 1, size - 1));
  } else {
    check_bounds(mode & 1, mode & 2, Bytes(data + 1, size - 1));
  }
  return 0;
}
