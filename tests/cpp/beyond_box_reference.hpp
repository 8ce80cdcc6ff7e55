// The beyond-box set (beyond_box.hpp) in exact rational arithmetic (GMP),
// straight from the model: every sign case of v and v_c, and in each the
// plant's own formula at every corner of the case's closed box (J, B, d, F
// and both speeds' ends), nothing clever; then the cases' intervals merged.
// Shared by the beyond-box tests.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "accel/beyond_box.hpp"

namespace accel::reference {

struct ExactPiece {
  mpq_class lo, hi;
};

struct ExactBeyondBox {
  std::vector<ExactPiece> pieces;
  std::optional<mpq_class> worst_error;
  mpq_class torque;
  std::optional<ExactPiece> torque_range;
};

// A closed sign part of a speed range: its sign and its ends.
struct SpeedPart {
  int sign;
  mpq_class lo, hi;
};

inline std::vector<SpeedPart> speed_parts(const mpq_class& lo, const mpq_class& hi) {
  std::vector<SpeedPart> parts;
  if (lo < 0) parts.push_back({-1, lo, hi < 0 ? hi : mpq_class(0)});
  if (lo <= 0 && hi >= 0) parts.push_back({0, 0, 0});
  if (hi > 0) parts.push_back({1, lo > 0 ? lo : mpq_class(0), hi});
  return parts;
}

inline mpq_class q(double x) { return mpq_class(x); }
inline mpq_class q_or_zero(const std::optional<double>& x) { return x ? q(*x) : mpq_class(0); }

struct ExactModel {
  mpq_class j_lo, j_hi, b_lo, b_hi, d_lo, d_hi, f_lo, f_hi, j_hat, b_hat, fc_hat, e;
  std::optional<mpq_class> a_des, torque;
  bool measured;
  mpq_class speed;  // v, or v_m
};

inline ExactModel exact_model(const BeyondBoxParameters& p) {
  ExactModel m;
  m.j_hat = q(*p.j_hat);
  m.b_hat = q(*p.b_hat);
  const auto ends = [](const mpq_class& hat, const std::optional<double>& half,
                       const std::optional<double>& pct, const std::optional<double>& lo,
                       const std::optional<double>& hi, mpq_class& out_lo, mpq_class& out_hi) {
    if (half) {
      out_lo = hat - q(*half);
      out_hi = hat + q(*half);
    } else if (pct) {
      out_lo = hat * (100 - q(*pct)) / 100;
      out_hi = hat * (100 + q(*pct)) / 100;
    } else {
      out_lo = q(*lo);
      out_hi = q(*hi);
    }
  };
  ends(m.j_hat, p.r_j, p.pct_j, p.j_min, p.j_max, m.j_lo, m.j_hi);
  ends(m.b_hat, p.r_b, p.pct_b, p.b_min, p.b_max, m.b_lo, m.b_hi);
  m.d_hi = q(*p.d_max);
  m.d_lo = p.d_min ? q(*p.d_min) : mpq_class(-m.d_hi);
  m.f_lo = q_or_zero(p.fc_min);
  m.f_hi = q_or_zero(p.fc_max);
  m.fc_hat = q_or_zero(p.fc_hat);
  m.e = q_or_zero(p.v_err);
  if (p.a_des) m.a_des = q(*p.a_des);
  if (p.torque) m.torque = q(*p.torque);
  m.measured = p.v_measured.has_value();
  m.speed = q(m.measured ? *p.v_measured : *p.velocity);
  return m;
}

inline mpq_class command(const ExactModel& m, const mpq_class& v_c, int s_c) {
  if (m.torque) return *m.torque;
  return m.j_hat * *m.a_des + m.b_hat * v_c + m.fc_hat * s_c;
}

// The plant: moving with sign s, or sticking.
inline mpq_class acceleration(const mpq_class& j, const mpq_class& b, const mpq_class& d,
                              const mpq_class& f, const mpq_class& v, int s, const mpq_class& tau) {
  if (s != 0) return (tau - b * v - f * s + d) / j;
  const mpq_class torque = tau + d;
  mpq_class g = 0;
  if (torque > f) g = torque - f;
  if (torque < -f) g = torque + f;
  return g / j;
}

inline std::vector<SpeedPart> true_parts(const ExactModel& m) {
  return m.measured ? speed_parts(m.speed - m.e, m.speed + m.e) : speed_parts(m.speed, m.speed);
}
inline std::vector<SpeedPart> command_parts(const ExactModel& m) {
  return m.measured ? speed_parts(m.speed, m.speed) : speed_parts(m.speed - m.e, m.speed + m.e);
}

inline ExactBeyondBox exact_beyond_box(const BeyondBoxParameters& p) {
  const ExactModel m = exact_model(p);
  std::vector<ExactPiece> cases;
  for (const SpeedPart& v : true_parts(m)) {
    for (const SpeedPart& c : command_parts(m)) {
      std::optional<ExactPiece> piece;
      for (const mpq_class& vv : {v.lo, v.hi})
        for (const mpq_class& vc : {c.lo, c.hi})
          for (const mpq_class& j : {m.j_lo, m.j_hi})
            for (const mpq_class& b : {m.b_lo, m.b_hi})
              for (const mpq_class& d : {m.d_lo, m.d_hi})
                for (const mpq_class& f : {m.f_lo, m.f_hi}) {
                  const mpq_class a = acceleration(j, b, d, f, vv, v.sign, command(m, vc, c.sign));
                  if (!piece) piece = ExactPiece{a, a};
                  piece->lo = std::min(piece->lo, a);
                  piece->hi = std::max(piece->hi, a);
                }
      cases.push_back(*piece);
    }
  }
  std::sort(cases.begin(), cases.end(),
            [](const ExactPiece& x, const ExactPiece& y) { return x.lo < y.lo; });
  ExactBeyondBox out;
  for (const ExactPiece& c : cases) {
    if (!out.pieces.empty() && c.lo <= out.pieces.back().hi) {
      out.pieces.back().hi = std::max(out.pieces.back().hi, c.hi);
    } else {
      out.pieces.push_back(c);
    }
  }
  if (m.a_des) {
    out.worst_error = std::max(out.pieces.back().hi - *m.a_des, *m.a_des - out.pieces.front().lo);
  }
  const SpeedPart nominal = speed_parts(m.speed, m.speed).front();
  out.torque = command(m, m.speed, nominal.sign);
  if (m.a_des && !m.measured && m.e > 0) {
    std::optional<ExactPiece> range;
    for (const SpeedPart& c : command_parts(m)) {
      for (const mpq_class& vc : {c.lo, c.hi}) {
        const mpq_class t = command(m, vc, c.sign);
        if (!range) range = ExactPiece{t, t};
        range->lo = std::min(range->lo, t);
        range->hi = std::max(range->hi, t);
      }
    }
    out.torque_range = range;
  }
  return out;
}

}  // namespace accel::reference
