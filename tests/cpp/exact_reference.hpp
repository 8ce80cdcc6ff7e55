// The lesson's bounds in exact rational arithmetic (GMP), straight from its
// formulas, and the checks a certified result must pass against them. Shared
// by the certified tests and the fuzz target.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "accel/certified.hpp"

namespace accel::reference {

struct ExactParameters {
  std::optional<mpq_class> j_hat, b_hat, r_j, r_b, d_max, j_min, j_max, b_min, b_max, d_min,
      velocity, a_des, torque;
};

inline std::optional<mpq_class> exact(const std::optional<double>& x) {
  if (!x) return std::nullopt;
  return mpq_class(*x);  // mpq_set_d is exact
}

inline ExactParameters exact_parameters(const ParameterSet& p) {
  return {exact(p.j_hat),    exact(p.b_hat), exact(p.r_j),   exact(p.r_b),   exact(p.d_max),
          exact(p.j_min),    exact(p.j_max), exact(p.b_min), exact(p.b_max), exact(p.d_min),
          exact(p.velocity), exact(p.a_des), exact(p.torque)};
}

// "-1.25e-3" as an exact rational; the caller passes a valid decimal.
inline mpq_class exact_decimal(std::string_view text) {
  const auto e = text.find_first_of("eE");
  const auto mantissa = text.substr(0, e);
  long exponent = e == std::string_view::npos ? 0 : std::stol(std::string(text.substr(e + 1)));
  const auto point = mantissa.find('.');
  if (point != std::string_view::npos) exponent -= static_cast<long>(mantissa.size() - point - 1);
  std::string digits;
  for (const char c : mantissa) {
    if (c >= '0' && c <= '9') digits += c;
  }
  mpz_class n(digits, 10);
  if (mantissa.front() == '-') n = -n;
  mpz_class power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(exponent)));
  if (exponent >= 0) return mpq_class(n * power);
  mpq_class q(n, power);
  q.canonicalize();
  return q;
}

struct ExactBounds {
  mpq_class torque;
  mpq_class n_min, n_max;
  std::array<mpq_class, 4> candidates;  // (N_min,J_min) (N_min,J_max) (N_max,J_min) (N_max,J_max)
  mpq_class a_min, a_max;
  std::optional<mpq_class> worst_error;
  mpq_class j_min, j_max, b_min, b_max, d_min, d_max;  // the box
};

// For parameters the core accepted: the lesson's formulas, nothing clever.
inline ExactBounds exact_bounds(const ExactParameters& p) {
  const bool half_widths = p.r_j.has_value();
  const mpq_class j_lo = half_widths ? mpq_class(*p.j_hat - *p.r_j) : *p.j_min;
  const mpq_class j_hi = half_widths ? mpq_class(*p.j_hat + *p.r_j) : *p.j_max;
  const mpq_class b_lo = half_widths ? mpq_class(*p.b_hat - *p.r_b) : *p.b_min;
  const mpq_class b_hi = half_widths ? mpq_class(*p.b_hat + *p.r_b) : *p.b_max;
  const mpq_class d_lo = half_widths ? mpq_class(-*p.d_max) : *p.d_min;
  const mpq_class d_hi = *p.d_max;
  const mpq_class& v = *p.velocity;

  ExactBounds b;
  b.torque = p.a_des ? mpq_class(*p.j_hat * *p.a_des + *p.b_hat * v) : *p.torque;
  const mpq_class with_b_lo = -b_lo * v;
  const mpq_class with_b_hi = -b_hi * v;
  b.n_min = b.torque + std::min(with_b_lo, with_b_hi) + d_lo;
  b.n_max = b.torque + std::max(with_b_lo, with_b_hi) + d_hi;
  b.candidates = {b.n_min / j_lo, b.n_min / j_hi, b.n_max / j_lo, b.n_max / j_hi};
  b.a_min = *std::min_element(b.candidates.begin(), b.candidates.end());
  b.a_max = *std::max_element(b.candidates.begin(), b.candidates.end());
  if (p.a_des) b.worst_error = std::max(abs(b.a_min - *p.a_des), abs(b.a_max - *p.a_des));
  b.j_min = j_lo;
  b.j_max = j_hi;
  b.b_min = b_lo;
  b.b_max = b_hi;
  b.d_min = d_lo;
  b.d_max = d_hi;
  return b;
}

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();

inline bool at_or_below(double x, const mpq_class& q) {
  if (std::isinf(x)) return x < 0;
  return mpq_class(x) <= q;
}
inline bool at_or_above(double x, const mpq_class& q) {
  if (std::isinf(x)) return x > 0;
  return mpq_class(x) >= q;
}
// x is the largest double <= q (DBL_MAX for q above it, -inf below -DBL_MAX).
inline bool is_floor(double x, const mpq_class& q) {
  return at_or_below(x, q) && (x == kMax || !at_or_below(std::nextafter(x, kInf), q));
}
inline bool is_ceil(double x, const mpq_class& q) {
  return at_or_above(x, q) && (x == -kMax || !at_or_above(std::nextafter(x, -kInf), q));
}

// Empty when the result encloses the exact bounds (and, if it claims to be
// tightest, has the tightest endpoints); otherwise what is wrong.
inline std::string violation(const CertifiedBounds& b, const ExactBounds& e, bool points) {
  std::ostringstream out;
  out.precision(17);
  const bool tight = points && b.tightest;
  const auto expect = [&](bool holds, const char* what, Interval i, const mpq_class& lo,
                          const mpq_class& hi) {
    if (!holds) {
      out << what << " [" << i.lo << ", " << i.hi << "] vs exact [" << lo.get_d() << ", "
          << hi.get_d() << "]; ";
    }
  };
  const auto check = [&](const char* what, Interval i, const mpq_class& lo, const mpq_class& hi) {
    expect(at_or_below(i.lo, lo) && at_or_above(i.hi, hi), what, i, lo, hi);
    if (tight) expect(is_floor(i.lo, lo) && is_ceil(i.hi, hi), what, i, lo, hi);
  };
  check("torque", b.torque, e.torque, e.torque);
  check("numerator", b.numerator, e.n_min, e.n_max);
  check("acceleration", b.acceleration, e.a_min, e.a_max);
  // Each end on its own, enclosed on both sides.
  const auto check_ends = [&](const char* what, const EnclosedEnds& ends, const mpq_class& min,
                              const mpq_class& max) {
    check(what, ends.min, min, min);
    check(what, ends.max, max, max);
  };
  check_ends("numerator ends", b.numerator_ends, e.n_min, e.n_max);
  check_ends("acceleration ends", b.acceleration_ends, e.a_min, e.a_max);
  check("box inertia", b.box.inertia, e.j_min, e.j_max);
  check("box damping", b.box.damping, e.b_min, e.b_max);
  check("box disturbance", b.box.disturbance, e.d_min, e.d_max);
  check_ends("inertia ends", b.box.inertia_ends, e.j_min, e.j_max);
  check_ends("damping ends", b.box.damping_ends, e.b_min, e.b_max);
  check_ends("disturbance ends", b.box.disturbance_ends, e.d_min, e.d_max);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& c = b.candidates[k];
    check("candidate", c.acceleration, e.candidates[k], e.candidates[k]);
    if (e.candidates[k] == e.a_min && !c.attains_min)
      out << "candidate " << k << " attains a_min; ";
    if (e.candidates[k] == e.a_max && !c.attains_max)
      out << "candidate " << k << " attains a_max; ";
  }
  if (e.worst_error.has_value() != b.worst_error.has_value()) out << "worst error presence; ";
  if (e.worst_error && b.worst_error) {
    const Interval w{0, *b.worst_error};
    expect(at_or_above(w.hi, *e.worst_error), "worst error", w, *e.worst_error, *e.worst_error);
    if (tight) expect(is_ceil(w.hi, *e.worst_error), "worst error", w, 0, *e.worst_error);
    const Interval at_least = b.worst_error_enclosure.value_or(Interval{kInf, -kInf});
    expect(at_least.hi == *b.worst_error && at_or_below(at_least.lo, *e.worst_error),
           "worst error enclosure", at_least, *e.worst_error, *e.worst_error);
  }
  return out.str();
}

}  // namespace accel::reference
