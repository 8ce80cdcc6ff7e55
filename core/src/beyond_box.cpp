// The beyond-box bound (beyond_box.hpp): one algorithm over two arithmetics,
// round to nearest (Plain) and exact expansions (Exact), so the plain and the
// certified bound take every case split, corner and merge by the same rules.

#include "accel/beyond_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "accel/certified.hpp"
#include "beyond_box_rules.hpp"
#include "expansion.hpp"
#include "request_grid.hpp"

namespace accel {
namespace {

using P = BeyondBoxParameters;
using Field = std::optional<double> P::*;
using beyond_box::Forms;
using beyond_box::RangeForm;

constexpr double kInf = std::numeric_limits<double>::infinity();

int sign_of(double x) { return (x > 0) - (x < 0); }

// Round to nearest, as bounds.cpp evaluates today's bound.
struct Plain {
  using V = double;
  V coefficient(double x) const { return x; }
  V coefficient_sum(double a, double b) const { return a + b; }
  V percent_end(double hat, double signed_pct) const { return hat * (1 + signed_pct / 100); }
  V speed(double x) const { return x; }
  V speed_sum(double a, double b) const { return a + b; }
  V zero() const { return 0; }
  V times(const V& coefficient, const V& speed) const { return coefficient * speed; }
  V plus(const V& a, const V& b) const { return a + b; }
  V minus(const V& a, const V& b) const { return a - b; }
  int sign(const V& a) const { return sign_of(a); }
  bool less(const V& a, const V& b) const { return a < b; }
  bool less_ratio(const V& n1, const V& j1, const V& n2, const V& j2) const {
    return n1 / j1 < n2 / j2;
  }
  double down(const V& n, const V& j) const { return n / j; }
  double up(const V& n, const V& j) const { return n / j; }
};

// Exact values as nonoverlapping expansions (Shewchuk), torque-level
// quantities scaled by 100 so that a percentage's end is a finite sum of
// products of doubles; speeds and requests unscaled, so that every product
// of a coefficient and a speed, and every ratio of two coefficients, keeps
// one scale. expansion.hpp's sums hold a fixed few products; these grow with
// the case, so they are vectors, compressed after every operation.
class Exact {
 public:
  struct V {
    std::vector<double> c;  // increasing magnitude, no zeros
  };

  V coefficient(double x) { return scale(V{nonzero(x)}, 100); }
  V coefficient_sum(double a, double b) { return scale(grow(V{nonzero(a)}, b), 100); }
  V percent_end(double hat, double signed_pct) {
    return plus(scale(V{nonzero(hat)}, 100), scale(V{nonzero(hat)}, signed_pct));
  }
  V speed(double x) const { return V{nonzero(x)}; }
  V speed_sum(double a, double b) const { return grow(V{nonzero(a)}, b); }
  V zero() const { return {}; }
  V times(const V& a, const V& b) {
    V out;
    for (const double y : b.c) out = plus(out, scale(a, y));
    return out;
  }
  V plus(const V& a, const V& b) const {
    V out = a;
    for (const double y : b.c) out = grow(out, y);
    return compressed(out);
  }
  V minus(const V& a, const V& b) const { return plus(a, negated(b)); }
  int sign(const V& a) const { return a.c.empty() ? 0 : sign_of(a.c.back()); }
  bool less(const V& a, const V& b) const { return sign(minus(a, b)) < 0; }
  bool less_ratio(const V& n1, const V& j1, const V& n2, const V& j2) {
    return sign(minus(times(n1, j2), times(n2, j1))) < 0;
  }
  // The largest double <= n/j, for j > 0.
  double down(const V& n, const V& j) {
    if (sign(n) == 0) return 0;
    double q = approximate(n) / approximate(j);
    if (!std::isfinite(q) || !exact::within_window(std::fabs(q))) {
      failed_ = true;
      return q;
    }
    const auto remainder_sign = [&](double x) { return sign(minus(n, scale(j, x))); };
    while (!failed_ && remainder_sign(q) < 0) q = std::nextafter(q, -kInf);
    while (!failed_) {
      const double next = std::nextafter(q, kInf);
      if (remainder_sign(next) < 0) break;
      q = next;
    }
    return q;
  }
  double up(const V& n, const V& j) { return -down(negated(n), j); }

  [[nodiscard]] bool failed() const { return failed_; }

 private:
  static std::vector<double> nonzero(double x) {
    return x == 0 ? std::vector<double>{} : std::vector<double>{x};
  }
  static V negated(V a) {
    for (double& x : a.c) x = -x;
    return a;
  }
  static double approximate(const V& a) {
    double s = 0;
    for (const double x : a.c) s += x;
    return s;
  }
  // Grow-expansion with zero elimination.
  static V grow(const V& e, double b) {
    V out;
    out.c.reserve(e.c.size() + 1);
    double q = b;
    for (const double x : e.c) {
      const auto [s, error] = exact::two_sum(q, x);
      if (error != 0) out.c.push_back(error);
      q = s;
    }
    if (q != 0) out.c.push_back(q);
    return out;
  }
  // Shewchuk's compress: the same value in fewer components, the largest
  // within an ulp of the sum.
  static V compressed(const V& e) {
    const std::size_t m = e.c.size();
    if (m < 2) return e;
    std::vector<double> g(m);
    std::size_t bottom = m - 1;
    double q = e.c[m - 1];
    for (std::size_t i = m - 1; i-- > 0;) {
      const auto [s, error] = exact::two_sum(q, e.c[i]);
      if (error != 0) {
        g[bottom--] = s;
        q = error;
      } else {
        q = s;
      }
    }
    V out;
    for (std::size_t i = bottom + 1; i < m; ++i) {
      const auto [s, error] = exact::two_sum(g[i], q);
      if (error != 0) out.c.push_back(error);
      q = s;
    }
    if (q != 0) out.c.push_back(q);
    return out;
  }
  // e times b exactly, inside expansion.hpp's window.
  V scale(const V& e, double b) {
    V out;
    if (b == 0) return out;
    for (const double x : e.c) {
      if (!exact::within_window(x, b, x * b)) failed_ = true;
      const auto [hi, lo] = exact::two_product(x, b);
      out = grow(grow(out, lo), hi);
    }
    return compressed(out);
  }

  bool failed_ = false;
};

template <class A>
struct Range {
  typename A::V lo;
  typename A::V hi;
};

// n/j with j > 0.
template <class A>
struct Ratio {
  typename A::V n;
  typename A::V j;
};

template <class A>
struct Piece {
  Ratio<A> lo;
  Ratio<A> hi;
};

// One sign part of a speed's range, closed.
template <class A>
struct Part {
  int sign;
  Range<A> range;
};

template <class A>
std::vector<Part<A>> parts_of(A& a, const Range<A>& r) {
  const int lo = a.sign(r.lo);
  const int hi = a.sign(r.hi);
  std::vector<Part<A>> parts;
  if (lo < 0) parts.push_back({-1, {r.lo, hi < 0 ? r.hi : a.zero()}});
  if (lo <= 0 && hi >= 0) parts.push_back({0, {a.zero(), a.zero()}});
  if (hi > 0) parts.push_back({1, {lo > 0 ? r.lo : a.zero(), r.hi}});
  return parts;
}

// The least and greatest coefficient times speed: at the corners.
template <class A>
Range<A> bilinear(A& a, const Range<A>& coefficient, const Range<A>& speed) {
  Range<A> out{a.times(coefficient.lo, speed.lo), a.times(coefficient.lo, speed.lo)};
  for (const auto& corner : {a.times(coefficient.lo, speed.hi), a.times(coefficient.hi, speed.lo),
                             a.times(coefficient.hi, speed.hi)}) {
    if (a.less(corner, out.lo)) out.lo = corner;
    if (a.less(out.hi, corner)) out.hi = corner;
  }
  return out;
}

template <class A>
Range<A> sum(A& a, const Range<A>& x, const Range<A>& y) {
  return {a.plus(x.lo, y.lo), a.plus(x.hi, y.hi)};
}

// s * x over x's range, s in {-1, 0, 1}.
template <class A>
Range<A> signed_range(A& a, int s, const Range<A>& x) {
  if (s > 0) return x;
  if (s < 0) return {a.minus(a.zero(), x.hi), a.minus(a.zero(), x.lo)};
  return {a.zero(), a.zero()};
}

// The model's variables in arithmetic A, each over its hull (beyond_box.hpp).
template <class A>
struct Model {
  Range<A> inertia, damping, disturbance, friction;
  Range<A> j_hat, b_hat, fc_hat, torque;  // of the command
  std::optional<Range<A>> a_des;
  Range<A> true_speed, command_speed, nominal_speed;
  bool measured;
  bool measurement_error;  // E > 0 somewhere in its interval
};

template <class A>
Model<A> model_of(A& a, const P& lo, const P& hi, const Forms& forms) {
  Model<A> m;
  const auto coefficient = [&](Field f) {
    return Range<A>{a.coefficient(*(lo.*f)), a.coefficient(*(hi.*f))};
  };
  const auto speed = [&](Field f) { return Range<A>{a.speed(*(lo.*f)), a.speed(*(hi.*f))}; };
  const auto range = [&](RangeForm form, Field hat, Field half, Field pct, Field end_lo,
                         Field end_hi) -> Range<A> {
    switch (form) {
      case RangeForm::half_width:
        return {a.coefficient_sum(*(lo.*hat), -*(hi.*half)),
                a.coefficient_sum(*(hi.*hat), *(hi.*half))};
      case RangeForm::percent:
        return {a.percent_end(*(lo.*hat), -*(hi.*pct)), a.percent_end(*(hi.*hat), *(hi.*pct))};
      case RangeForm::ends:
        break;
    }
    return {a.coefficient(*(lo.*end_lo)), a.coefficient(*(hi.*end_hi))};
  };
  m.inertia = range(forms.inertia, &P::j_hat, &P::r_j, &P::pct_j, &P::j_min, &P::j_max);
  m.damping = range(forms.damping, &P::b_hat, &P::r_b, &P::pct_b, &P::b_min, &P::b_max);
  m.disturbance = forms.disturbance_ends
                      ? Range<A>{a.coefficient(*lo.d_min), a.coefficient(*hi.d_max)}
                      : Range<A>{a.coefficient(-*hi.d_max), a.coefficient(*hi.d_max)};
  m.friction = {a.coefficient(lo.fc_min.value_or(0)), a.coefficient(hi.fc_max.value_or(0))};
  m.j_hat = coefficient(&P::j_hat);
  m.b_hat = coefficient(&P::b_hat);
  m.fc_hat = {a.coefficient(lo.fc_hat.value_or(0)), a.coefficient(hi.fc_hat.value_or(0))};
  if (lo.a_des) {
    m.a_des = speed(&P::a_des);
  } else {
    m.torque = coefficient(&P::torque);
  }
  const double e = hi.v_err.value_or(0);
  m.measured = forms.measured;
  m.measurement_error = e > 0;
  const Field given = forms.measured ? &P::v_measured : &P::velocity;
  const Range<A> widened{a.speed_sum(*(lo.*given), -e), a.speed_sum(*(hi.*given), e)};
  m.nominal_speed = speed(given);
  m.true_speed = forms.measured ? widened : m.nominal_speed;
  m.command_speed = forms.measured ? m.nominal_speed : widened;
  return m;
}

// The command over one part of v_c.
template <class A>
Range<A> command_range(A& a, const Model<A>& m, const Part<A>& command_speed) {
  if (!m.a_des) return m.torque;
  return sum(a, sum(a, bilinear(a, m.j_hat, *m.a_des), bilinear(a, m.b_hat, command_speed.range)),
             signed_range(a, command_speed.sign, m.fc_hat));
}

template <class A>
Range<A> command_hull(A& a, const Model<A>& m, const Range<A>& command_speed) {
  std::optional<Range<A>> hull;
  for (const auto& part : parts_of(a, command_speed)) {
    const Range<A> t = command_range(a, m, part);
    if (!hull) {
      hull = t;
      continue;
    }
    if (a.less(t.lo, hull->lo)) hull->lo = t.lo;
    if (a.less(hull->hi, t.hi)) hull->hi = t.hi;
  }
  return *hull;
}

// a = n/J at the J an end takes by n's sign (the four-quotient rule).
template <class A>
Ratio<A> lower_end(A& a, const Model<A>& m, typename A::V n) {
  const bool nonnegative = a.sign(n) >= 0;
  return {std::move(n), nonnegative ? m.inertia.hi : m.inertia.lo};
}
template <class A>
Ratio<A> upper_end(A& a, const Model<A>& m, typename A::V n) {
  const bool nonnegative = a.sign(n) >= 0;
  return {std::move(n), nonnegative ? m.inertia.lo : m.inertia.hi};
}

// The accelerations of one sign case.
template <class A>
Piece<A> case_piece(A& a, const Model<A>& m, const Part<A>& v, const Part<A>& v_c) {
  const Range<A> t = command_range(a, m, v_c);
  const Range<A>& f = m.friction;
  if (v.sign != 0) {
    const Range<A> bv = bilinear(a, m.damping, v.range);
    Range<A> n = sum(a, t, Range<A>{a.minus(a.zero(), bv.hi), a.minus(a.zero(), bv.lo)});
    n = sum(a, sum(a, n, signed_range(a, -v.sign, f)), m.disturbance);
    return {lower_end(a, m, n.lo), upper_end(a, m, n.hi)};
  }
  // Sticking: g(Q, F) = sgn(Q) max(|Q| - F, 0), Q = tau + d.
  const Range<A> q = sum(a, t, m.disturbance);
  const auto clamp_above = [&](typename A::V x) { return a.sign(x) > 0 ? x : a.zero(); };
  const auto clamp_below = [&](typename A::V x) { return a.sign(x) < 0 ? x : a.zero(); };
  auto g_lo = a.sign(q.lo) > 0 ? clamp_above(a.minus(q.lo, f.hi)) : clamp_below(a.plus(q.lo, f.lo));
  auto g_hi =
      a.sign(q.hi) >= 0 ? clamp_above(a.minus(q.hi, f.lo)) : clamp_below(a.plus(q.hi, f.hi));
  return {lower_end(a, m, std::move(g_lo)), upper_end(a, m, std::move(g_hi))};
}

// The union of the cases' intervals as disjoint pieces in increasing order.
template <class A>
std::vector<Piece<A>> pieces_of(A& a, const Model<A>& m) {
  std::vector<Piece<A>> cases;
  const auto true_parts = parts_of(a, m.true_speed);
  // A given torque does not depend on v_c: one part stands for all.
  const auto command_parts =
      m.a_des ? parts_of(a, m.command_speed) : std::vector<Part<A>>{{0, {a.zero(), a.zero()}}};
  for (const auto& v : true_parts) {
    for (const auto& v_c : command_parts) cases.push_back(case_piece(a, m, v, v_c));
  }
  const auto less = [&](const Ratio<A>& x, const Ratio<A>& y) {
    return a.less_ratio(x.n, x.j, y.n, y.j);
  };
  std::sort(cases.begin(), cases.end(),
            [&](const Piece<A>& x, const Piece<A>& y) { return less(x.lo, y.lo); });
  std::vector<Piece<A>> merged;
  for (auto& c : cases) {
    if (!merged.empty() && !less(merged.back().hi, c.lo)) {
      if (less(merged.back().hi, c.hi)) merged.back().hi = std::move(c.hi);
      continue;
    }
    merged.push_back(std::move(c));
  }
  return merged;
}

// The bound in arithmetic A, ends rounded down and up by A.
template <class A>
struct Evaluated {
  Interval torque;
  std::optional<Interval> torque_range;
  std::vector<Interval> pieces;
  std::optional<double> worst_error;
};

template <class A>
Evaluated<A> evaluate(A& a, const P& lo, const P& hi, const Forms& forms) {
  const Model<A> m = model_of(a, lo, hi, forms);
  Evaluated<A> out;
  const typename A::V one = a.coefficient(1);
  const auto torque_interval = [&](const Range<A>& t) {
    return Interval{a.down(t.lo, one), a.up(t.hi, one)};
  };
  out.torque = torque_interval(m.a_des ? command_hull(a, m, m.nominal_speed) : m.torque);
  if (m.a_des && !m.measured && m.measurement_error) {
    out.torque_range = torque_interval(command_hull(a, m, m.command_speed));
  }
  const auto pieces = pieces_of(a, m);
  for (const auto& p : pieces) out.pieces.push_back({a.down(p.lo.n, p.lo.j), a.up(p.hi.n, p.hi.j)});
  if (m.a_des) {
    // max(a_max - a_des, a_des - a_min) at its largest: (N - a_des J)/J.
    const Ratio<A>& least = pieces.front().lo;
    const Ratio<A>& greatest = pieces.back().hi;
    const auto a_j = [&](const Ratio<A>& r, const typename A::V& request) {
      return a.times(r.j, request);
    };
    const double above = a.up(a.minus(greatest.n, a_j(greatest, m.a_des->lo)), greatest.j);
    const double below = a.up(a.minus(a_j(least, m.a_des->hi), least.n), least.j);
    out.worst_error = std::max(above, below);
  }
  return out;
}

Result<Forms> checked_forms(const P& lo, const P& hi) {
  const auto forms = beyond_box::forms_of(lo);
  if (!forms.ok()) return forms;
  // The widest box: the levels high, the nominals low (certified.cpp's corners).
  P widest = lo;
  for (const Field f : std::initializer_list<Field>{&P::r_j, &P::r_b, &P::d_max, &P::pct_j,
                                                    &P::pct_b, &P::fc_max, &P::v_err}) {
    widest.*f = hi.*f;
  }
  for (const P* corner : std::initializer_list<const P*>{&lo, &widest, &hi}) {
    if (auto broken = beyond_box::check(*corner, forms.value())) return *broken;
  }
  return forms;
}

InputError beyond_largest() {
  return InputError{
      "the acceleration bound is beyond the largest number this lab can hold (about 1.8e308)", {}};
}

InputError outside_window() {
  return InputError{
      "certified beyond-box bounds hold products of the inputs exactly only for magnitudes in "
      "[2^-900, 2^900]; these inputs leave that range (the plain bound still answers)",
      {}};
}

template <class Bounds>
void set_hull(Bounds& b) {
  b.acceleration = {b.pieces.front().lo, b.pieces.back().hi};
}

// The ParameterSet of today's keys as intervals, for certified_bounds.
IntervalParameterSet today_intervals(const IntervalBeyondBoxParameters& p) {
  IntervalParameterSet out;
  const ParameterSet lo = beyond_box::today_parameters(p.lower());
  const ParameterSet hi = beyond_box::today_parameters(p.upper());
  for (const ParameterName& name : parameter_names()) {
    if (lo.*name.field) out.set(name.key, Interval{*(lo.*name.field), *(hi.*name.field)});
  }
  return out;
}

}  // namespace

Result<BeyondBoxBounds> beyond_box_bounds(const BeyondBoxParameters& p) {
  const auto forms = checked_forms(p, p);
  if (!forms.ok()) return forms.input_error();
  if (beyond_box::is_today(p, forms.value())) {
    const auto c = resolve_case(beyond_box::today_parameters(p));
    if (!c.ok()) return c.input_error();
    const auto b = acceleration_bounds(c.value().family, c.value().command);
    if (!b.ok()) return b.input_error();
    return BeyondBoxBounds{b.value().torque,
                           std::nullopt,
                           b.value().acceleration,
                           {b.value().acceleration},
                           b.value().worst_error};
  }
  Plain plain;
  const auto e = evaluate(plain, p, p, forms.value());
  BeyondBoxBounds b{e.torque.lo, std::nullopt, {}, e.pieces, e.worst_error};
  if (e.torque_range) b.torque_range = e.torque_range;
  set_hull(b);
  const auto finite = [](double x) { return std::isfinite(x); };
  bool all_finite = finite(b.torque) && (!b.worst_error || finite(*b.worst_error));
  for (const Interval& piece : b.pieces)
    all_finite = all_finite && finite(piece.lo) && finite(piece.hi);
  if (b.torque_range)
    all_finite = all_finite && finite(b.torque_range->lo) && finite(b.torque_range->hi);
  if (!all_finite) return beyond_largest();
  return b;
}

Result<CertifiedBeyondBoxBounds> certified_beyond_box_bounds(const IntervalBeyondBoxParameters& p) {
  for (const auto& name : beyond_box_names()) {
    const auto& lo = p.lower().*name.field;
    const auto& hi = p.upper().*name.field;
    if (lo && *lo > *hi) {
      return InputError{std::string(name.key) + " must be an interval with lo <= hi",
                        {std::string(name.key)}};
    }
  }
  const auto forms = checked_forms(p.lower(), p.upper());
  if (!forms.ok()) return forms.input_error();
  if (beyond_box::is_today(p.lower(), forms.value()) &&
      beyond_box::is_today(p.upper(), forms.value())) {
    const auto b = certified_bounds(today_intervals(p));
    if (!b.ok()) return b.input_error();
    return CertifiedBeyondBoxBounds{b.value().torque,       std::nullopt,
                                    b.value().acceleration, {b.value().acceleration},
                                    b.value().worst_error,  b.value().tightest};
  }
  Exact exact;
  const auto e = evaluate(exact, p.lower(), p.upper(), forms.value());
  if (exact.failed()) return outside_window();
  CertifiedBeyondBoxBounds b{e.torque, e.torque_range, {}, e.pieces, e.worst_error, true};
  set_hull(b);
  return b;
}

namespace {

std::optional<InputError> check_range(const SweepRange& range) {
  if (!(std::isfinite(range.from) && std::isfinite(range.to) && range.from < range.to &&
        std::isfinite(range.to - range.from))) {
    return InputError{"the sweep needs finite from < to", {"from", "to"}};
  }
  if (auto points = sweep_points(range.points); !points.ok()) return points.input_error();
  return std::nullopt;
}

template <class Bound>
Result<BeyondBoxBand> band_of(const SweepRange& range, Bound bound) {
  if (auto broken = check_range(range)) return *broken;
  BeyondBoxBand band;
  band.a_des = request_grid(range.from, range.to, range.points);
  band.piece_offsets.push_back(0);
  for (const double a_des : band.a_des) {
    const auto pieces = bound(a_des);
    if (!pieces.ok()) return pieces.input_error();
    band.a_min.push_back(pieces.value().front().lo);
    band.a_max.push_back(pieces.value().back().hi);
    for (const Interval& piece : pieces.value()) {
      band.piece_ends.push_back(piece.lo);
      band.piece_ends.push_back(piece.hi);
    }
    band.piece_offsets.push_back(static_cast<std::uint32_t>(band.piece_ends.size() / 2));
  }
  return band;
}

}  // namespace

Result<BeyondBoxBand> beyond_box_sweep(const BeyondBoxParameters& parameters,
                                       const SweepRange& range) {
  return band_of(range, [&](double a_des) -> Result<std::vector<Interval>> {
    BeyondBoxParameters at = parameters;
    at.a_des = a_des;
    const auto b = beyond_box_bounds(at);
    if (!b.ok()) return b.input_error();
    return b.value().pieces;
  });
}

Result<BeyondBoxBand> certified_beyond_box_sweep(const IntervalBeyondBoxParameters& parameters,
                                                 const SweepRange& range) {
  return band_of(range, [&](double a_des) -> Result<std::vector<Interval>> {
    IntervalBeyondBoxParameters at = parameters;
    at.set("aDes", a_des);
    const auto b = certified_beyond_box_bounds(at);
    if (!b.ok()) return b.input_error();
    return b.value().pieces;
  });
}

}  // namespace accel
