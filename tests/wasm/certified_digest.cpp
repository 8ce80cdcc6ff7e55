// Prints a digest of certified results over deterministic inputs, so that
// scripts/certified-digest.sh can check that native code and WebAssembly give
// the same bits: every magnitude from subnormal to near overflow, both forms,
// both commands, decimal inputs, decimal intervals, outward formatting, the
// box's hull and certified bands.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "accel/certified.hpp"
#include "accel/decimal_text.hpp"

namespace {

using accel::IntervalParameterSet;
using accel::ParameterSet;

// splitmix64: the same stream on every platform (unlike <random>'s distributions).
std::uint64_t state = 2024;
std::uint64_t next() {
  std::uint64_t z = state += 0x9E3779B97F4A7C15u;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
  return z ^ (z >> 31);
}

// FNV-1a over the bits of every result.
std::uint64_t digest = 14695981039346656037u;
void mix(std::uint64_t bits) {
  for (int i = 0; i < 8; ++i) {
    digest = (digest ^ ((bits >> (8 * i)) & 0xff)) * 1099511628211u;
  }
}
void mix(double x) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof x);
  mix(bits);
}
void mix(const std::string& text) {
  for (const char c : text) mix(static_cast<std::uint64_t>(static_cast<unsigned char>(c)));
}

void mix(const accel::Result<accel::CertifiedBounds>& result) {
  if (!result.ok()) return mix(result.error());
  const accel::CertifiedBounds& b = result.value();
  for (const double x : {b.torque.lo, b.torque.hi, b.numerator.lo, b.numerator.hi,
                         b.acceleration.lo, b.acceleration.hi, b.worst_error.value_or(-1.0)}) {
    mix(x);
  }
  for (const auto& c : b.candidates) {
    mix(c.acceleration.lo);
    mix(c.acceleration.hi);
    mix(std::uint64_t{c.attains_min} * 2 + c.attains_max);
  }
  for (const accel::Interval& range : {b.box.inertia, b.box.damping, b.box.disturbance}) {
    mix(range.lo);
    mix(range.hi);
  }
  mix(std::uint64_t{b.tightest});
  mix(accel::format_outward(b.acceleration, 6));
}

void mix(const accel::Result<accel::Band>& result) {
  if (!result.ok()) return mix(result.error());
  for (const auto* line : {&result.value().a_des, &result.value().a_min, &result.value().a_max,
                           &result.value().selected}) {
    for (const double x : *line) mix(x);
  }
}

// A positive double of one of four kinds: lesson-like, moderate, any finite
// bit pattern, or any magnitude from subnormal to near overflow.
double positive(int kind) {
  const std::uint64_t r = next();
  const double mantissa = 1 + std::ldexp(static_cast<double>(r >> 12), -52);
  if (kind == 0) return static_cast<double>(r % 41) / 10;
  if (kind == 1) return std::ldexp(mantissa, static_cast<int>(next() % 61) - 30);
  if (kind == 2) {
    double x = 0;
    std::memcpy(&x, &r, sizeof x);
    return std::isfinite(x) ? std::fabs(x) : 0.0;
  }
  return std::ldexp(mantissa, static_cast<int>(next() % 2098) - 1074);
}
double signed_value(int kind) {
  const double sign = next() % 2 ? 1 : -1;
  return sign * positive(kind);
}

ParameterSet doubles(int i) {
  const int kind = i % 4;
  ParameterSet p;
  p.j_hat = positive(kind);
  p.b_hat = positive(kind);
  if (i % 8 < 4) {
    p.r_j = *p.j_hat * static_cast<double>(next() % 4) / 4;
    p.r_b = *p.b_hat * static_cast<double>(next() % 3) / 2;
    p.d_max = positive(kind);
  } else {
    p.j_min = positive(kind);
    p.j_max = *p.j_min + positive(kind);
    p.b_min = positive(kind);
    p.b_max = *p.b_min + positive(kind);
    p.d_min = signed_value(kind);
    p.d_max = *p.d_min + positive(kind);
  }
  p.velocity = signed_value(kind);
  (i % 3 ? p.a_des : p.torque) = signed_value(kind);
  return p;
}

std::string decimal_text(bool may_be_negative) {
  const std::string sign = may_be_negative && next() % 2 ? "-" : "";
  const std::uint64_t digits = 1 + next() % 999;
  const int exponent = -static_cast<int>(next() % 4);
  return sign + std::to_string(digits) + "e" + std::to_string(exponent);
}

}  // namespace

int main() {
  for (int i = 0; i < 50'000; ++i) mix(certified_bounds(IntervalParameterSet::points(doubles(i))));
  for (int i = 0; i < 2'000; ++i) {
    IntervalParameterSet p;
    for (const char* key : {"jHat", "bHat", "rJ", "rB", "dMax", "v", "aDes"}) {
      p.set(key, accel::decimal_interval(decimal_text(std::string(key) == "v")).value());
    }
    mix(certified_bounds(p));
  }
  // Bands over every magnitude, the request varied by the sweep.
  for (int i = 0; i < 500; ++i) {
    ParameterSet p = doubles(i);
    p.a_des.reset();
    p.torque.reset();
    const double from = signed_value(i % 4);
    const accel::SweepRange range{from, from + positive(i % 4), 21};
    const accel::JointModel model{positive(i % 4), positive(i % 4), signed_value(i % 4)};
    mix(certified_sweep_band(IntervalParameterSet::points(p), range, model));
  }
  for (int i = 0; i < 5'000; ++i) {
    const std::uint64_t digits = next() % 1'000'000'007;
    const int exponent = static_cast<int>(next() % 700) - 350;
    const auto interval =
        accel::decimal_interval(std::to_string(digits) + "e" + std::to_string(exponent));
    mix(interval.value().lo);
    mix(interval.value().hi);
  }
  std::printf("%016llx\n", static_cast<unsigned long long>(digest));
}
