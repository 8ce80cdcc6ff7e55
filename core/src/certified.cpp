#include "accel/certified.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "accel/number_text.hpp"
#include "expansion.hpp"

namespace accel {
namespace {

using exact::DoubleSum;
using exact::ProductSum;

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();

// An endpoint of the model box (e.g. J_min) as it varies with the inputs
// over their intervals: its least and its greatest value, exact sums of inputs.
struct EndRange {
  DoubleSum min;
  DoubleSum max;
};

// A variable of the model box: J, W or d between its two endpoints.
struct BoxRange {
  EndRange lo;
  EndRange hi;
};

// The certified box. N = T0 + W v + d (see certified.hpp); the box's hull is
// [inertia.lo.min, inertia.hi.max] and so on.
struct Hull {
  BoxRange inertia;
  BoxRange w;
  BoxRange disturbance;
  Interval velocity;
  Interval j_hat;
  Interval b_hat;
  std::optional<Interval> a_des;  // the nominal command: T0 = Jhat a_des
  Interval torque;                // otherwise T0 = tau
  bool points;                    // every input a single double
};

using Field = std::optional<double> ParameterSet::*;
struct Term {
  double sign;  // +1 or -1
  Field parameter;
};

// lo and hi hold every parameter at its lower and upper end, validated.
Hull hull_of(const ParameterSet& lo, const ParameterSet& hi) {
  // sum(sign * parameter) is least with each parameter at the end its sign
  // makes least, and greatest at the other ends.
  const auto sum = [&](std::initializer_list<Term> terms) {
    EndRange r;
    for (const auto [sign, parameter] : terms) {
      r.min.push_back(sign * *((sign > 0 ? lo : hi).*parameter));
      r.max.push_back(sign * *((sign > 0 ? hi : lo).*parameter));
    }
    return r;
  };
  using P = ParameterSet;
  Hull h{};
  const bool half_widths = lo.r_j.has_value();
  h.j_hat = {*lo.j_hat, *hi.j_hat};
  h.b_hat = {*lo.b_hat, *hi.b_hat};
  h.velocity = {*lo.velocity, *hi.velocity};
  if (half_widths) {
    h.inertia = {sum({{1, &P::j_hat}, {-1, &P::r_j}}), sum({{1, &P::j_hat}, {1, &P::r_j}})};
    h.disturbance = {sum({{-1, &P::d_max}}), sum({{1, &P::d_max}})};
  } else {
    h.inertia = {sum({{1, &P::j_min}}), sum({{1, &P::j_max}})};
    h.disturbance = {sum({{1, &P::d_min}}), sum({{1, &P::d_max}})};
  }
  if (!lo.a_des) {  // W = -B
    h.torque = {*lo.torque, *hi.torque};
    h.w = half_widths ? BoxRange{sum({{-1, &P::b_hat}, {-1, &P::r_b}}),
                                 sum({{-1, &P::b_hat}, {1, &P::r_b}})}
                      : BoxRange{sum({{-1, &P::b_max}}), sum({{-1, &P::b_min}})};
  } else {
    h.a_des = Interval{*lo.a_des, *hi.a_des};
    // W = Bhat - B; with half-widths B = Bhat + s rB, so W = -s rB exactly.
    h.w = half_widths ? BoxRange{sum({{-1, &P::r_b}}), sum({{1, &P::r_b}})}
                      : BoxRange{sum({{1, &P::b_hat}, {-1, &P::b_max}}),
                                 sum({{1, &P::b_hat}, {-1, &P::b_min}})};
  }
  h.points = true;
  for (const ParameterName& name : parameter_names()) {
    h.points = h.points && lo.*name.field == hi.*name.field;
  }
  return h;
}

Result<Hull> certified_hull(const IntervalParameterSet& p) {
  for (const ParameterName& name : parameter_names()) {
    const auto& lo = p.lower().*name.field;
    const auto& hi = p.upper().*name.field;
    if (lo && *lo > *hi) {
      return InputError{std::string(name.key) + " must be an interval with lo <= hi, got [" +
                        shortest_text(*lo) + ", " + shortest_text(*hi) + "]"};
    }
  }
  // Each rule is monotone in each input, so it holds for every value in the
  // intervals once it holds at its worst corner, which is one of these.
  const ParameterSet widest = [&] {
    ParameterSet box = p.lower();
    box.r_j = p.upper().r_j;
    box.r_b = p.upper().r_b;
    box.d_max = p.upper().d_max;
    return box;
  }();
  for (const ParameterSet* corner : {&p.lower(), &widest, &p.upper()}) {
    const auto checked = resolve_case(*corner);
    if (!checked.ok()) return InputError{checked.error()};
  }
  return hull_of(p.lower(), p.upper());
}

double next_down(double x) { return std::nextafter(x, -kInf); }
double next_up(double x) { return std::nextafter(x, kInf); }

// The largest double <= a + b, by the sign of the TwoSum error. A lower end
// is never +inf, so only finite a + b can overflow to +inf.
double add_down(double a, double b) {
  const auto [s, error] = exact::two_sum(a, b);
  if (std::isinf(s)) return s > 0 && std::isfinite(a) && std::isfinite(b) ? kMax : s;
  return error < 0 ? next_down(s) : s;
}
double add_up(double a, double b) { return -add_down(-a, -b); }

// Interval arithmetic with outward rounding: each value an interval enclosing
// the exact one. Rounding to nearest, then one ulp outward, encloses the
// exact result even under underflow and overflow (next below +inf is DBL_MAX).
class Enclosing {
 public:
  using Value = Interval;

  Interval sum(const DoubleSum& terms) const {
    Interval s{0, 0};
    for (const double t : terms) s = {add_down(s.lo, t), add_up(s.hi, t)};
    return s;
  }
  Interval times(const DoubleSum& terms, double y) const {
    if (y == 0) return {0, 0};
    const Interval x = sum(terms);
    return y > 0 ? Interval{next_down(x.lo * y), next_up(x.hi * y)}
                 : Interval{next_down(x.hi * y), next_up(x.lo * y)};
  }
  Interval products(const ProductSum& terms) const {
    Interval s{0, 0};
    for (const auto [x, y] : terms) s = plus(s, times({x}, y));
    return s;
  }
  Interval plus(Interval a, Interval b) const { return {add_down(a.lo, b.lo), add_up(a.hi, b.hi)}; }
  Interval min(Interval a, Interval b) const {
    return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
  }
  Interval max(Interval a, Interval b) const {
    return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
  }
  // Bounds on n/J - shift for J > 0; picking the J end by sign avoids inf/inf.
  double down(Interval n, const DoubleSum& inertia = {1}, double shift = 0) const {
    const Interval j = sum(inertia);
    return add_down(next_down(n.lo >= 0 ? n.lo / j.hi : n.lo / j.lo), -shift);
  }
  double up(Interval n, const DoubleSum& inertia = {1}, double shift = 0) const {
    const Interval j = sum(inertia);
    return add_up(next_up(n.hi >= 0 ? n.hi / j.lo : n.hi / j.hi), -shift);
  }
};

// Exact values held as product sums; comparisons by exact signs, quotients by
// the remainder test. A quotient that cannot be evaluated exactly falls back to
// Enclosing; a comparison that cannot be decided marks the whole run undecided.
class Exact {
 public:
  using Value = ProductSum;

  ProductSum sum(const DoubleSum& terms) const { return times(terms, 1); }
  ProductSum times(const DoubleSum& terms, double y) const {
    ProductSum p;
    for (const double t : terms) p.push_back({t, y});
    return p;
  }
  ProductSum plus(ProductSum a, const ProductSum& b) const {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }
  ProductSum min(ProductSum a, ProductSum b) { return sign_of_difference(b, a) < 0 ? b : a; }
  ProductSum max(ProductSum a, ProductSum b) { return sign_of_difference(b, a) > 0 ? b : a; }
  // The largest double <= n/J - shift, and the smallest >=, for J > 0.
  double down(const ProductSum& n, const DoubleSum& inertia = {1}, double shift = 0) {
    if (const auto q = exact::floor_quotient(shifted(n, inertia, shift), inertia)) return *q;
    tightest_ = false;
    return fallback_.down(fallback_.products(n), inertia, shift);
  }
  double up(const ProductSum& n, const DoubleSum& inertia = {1}, double shift = 0) {
    if (const auto q = exact::ceil_quotient(shifted(n, inertia, shift), inertia)) return *q;
    tightest_ = false;
    return fallback_.up(fallback_.products(n), inertia, shift);
  }

  [[nodiscard]] bool undecided() const { return undecided_; }
  [[nodiscard]] bool tightest() const { return tightest_; }

 private:
  // n - shift J, whose quotient by J is n/J - shift.
  static ProductSum shifted(ProductSum n, const DoubleSum& inertia, double shift) {
    if (shift != 0) {
      for (const double j : inertia) n.push_back({-shift, j});
    }
    return n;
  }
  int sign_of_difference(const ProductSum& a, ProductSum b) {
    for (exact::Product& p : b) p.x = -p.x;
    const auto s = exact::sign(plus(a, b));
    if (!s) undecided_ = true;
    return s.value_or(0);
  }

  Enclosing fallback_;
  bool undecided_ = false;
  bool tightest_ = true;
};

// The extremes of x y over x in [x_lo, x_hi], y in y_range: at the corners.
template <class Arithmetic>
std::pair<typename Arithmetic::Value, typename Arithmetic::Value> bilinear_range(
    Arithmetic& a, const DoubleSum& x_lo, const DoubleSum& x_hi, Interval y_range) {
  auto lo = a.times(x_lo, y_range.lo);
  auto hi = lo;
  for (const auto& corner :
       {a.times(x_lo, y_range.hi), a.times(x_hi, y_range.lo), a.times(x_hi, y_range.hi)}) {
    lo = a.min(lo, corner);
    hi = a.max(hi, corner);
  }
  return {lo, hi};
}

// A band needs only the acceleration range.
enum class Scope { acceleration, everything };

// The lesson's bound over the hull, in either arithmetic.
template <class Arithmetic>
CertifiedBounds bound(const Hull& h, Arithmetic& a, Scope scope) {
  using Value = typename Arithmetic::Value;
  const auto [t0_min, t0_max] = h.a_des ? bilinear_range(a, {h.j_hat.lo}, {h.j_hat.hi}, *h.a_des)
                                        : std::pair{a.sum({h.torque.lo}), a.sum({h.torque.hi})};
  // N_min and N_max as they vary with the inputs: the least N_min and the
  // greatest N_max come from the hull of W; the other extremes bound
  // max over inputs of min(W_lo v, W_hi v) by min(max W_lo v, max W_hi v),
  // which is exact when v has one sign (and likewise for N_max).
  const auto [wv_min, wv_max] = bilinear_range(a, h.w.lo.min, h.w.hi.max, h.velocity);
  std::pair<Value, Value> n_min{a.plus(a.plus(t0_min, wv_min), a.sum(h.disturbance.lo.min)), {}};
  std::pair<Value, Value> n_max{{}, a.plus(a.plus(t0_max, wv_max), a.sum(h.disturbance.hi.max))};
  if (h.points) {
    n_min.second = n_min.first;
    n_max.first = n_max.second;
  } else {
    const auto w_lo_v = bilinear_range(a, h.w.lo.min, h.w.lo.max, h.velocity);
    const auto w_hi_v = bilinear_range(a, h.w.hi.min, h.w.hi.max, h.velocity);
    n_min.second =
        a.plus(a.plus(t0_max, a.min(w_lo_v.second, w_hi_v.second)), a.sum(h.disturbance.lo.max));
    n_max.first =
        a.plus(a.plus(t0_min, a.max(w_lo_v.first, w_hi_v.first)), a.sum(h.disturbance.hi.min));
  }

  CertifiedBounds b{};
  if (scope == Scope::everything) {
    if (h.a_des) {
      const auto [bv_min, bv_max] = bilinear_range(a, {h.b_hat.lo}, {h.b_hat.hi}, h.velocity);
      b.torque = {a.down(a.plus(t0_min, bv_min)), a.up(a.plus(t0_max, bv_max))};
    } else {
      b.torque = h.torque;
    }
    b.numerator = {a.down(n_min.first), a.up(n_max.second)};
  }

  // floor and ceil are monotone: the extreme floors and ceils of the
  // candidates are those of the exact a_min and a_max.
  b.acceleration = {kInf, -kInf};
  int index = 0;
  for (const End n : {End::min, End::max}) {
    for (const End j : {End::min, End::max}) {
      const auto& [n_least, n_greatest] = n == End::min ? n_min : n_max;
      const EndRange& inertia = j == End::min ? h.inertia.lo : h.inertia.hi;
      // N/J over N in [n_least, n_greatest] and J in inertia, J > 0.
      const Interval value =
          h.points
              ? Interval{a.down(n_least, inertia.min), a.up(n_least, inertia.min)}
              : Interval{std::min(a.down(n_least, inertia.min), a.down(n_least, inertia.max)),
                         std::max(a.up(n_greatest, inertia.min), a.up(n_greatest, inertia.max))};
      b.candidates[index++] = {n, j, value, false, false};
      b.acceleration = {std::min(b.acceleration.lo, value.lo),
                        std::max(b.acceleration.hi, value.hi)};
    }
  }

  // a_max - a_des and a_des - a_min, at their largest: a_max is N_max/J at
  // the hull's N_max and one of its J ends, a_min likewise.
  if (scope == Scope::everything && h.a_des) {
    double worst = -kInf;
    for (const DoubleSum* j : {&h.inertia.lo.min, &h.inertia.hi.max}) {
      worst = std::max(
          {worst, a.up(n_max.second, *j, h.a_des->lo), -a.down(n_min.first, *j, h.a_des->hi)});
    }
    b.worst_error = worst;
  }

  double min_hi = kInf;
  double max_lo = -kInf;
  for (const auto& c : b.candidates) {
    min_hi = std::min(min_hi, c.acceleration.hi);
    max_lo = std::max(max_lo, c.acceleration.lo);
  }
  for (auto& c : b.candidates) {
    c.attains_min = c.acceleration.lo <= min_hi;
    c.attains_max = c.acceleration.hi >= max_lo;
  }
  return b;
}

CertifiedBounds bound(const Hull& h, Scope scope) {
  Exact exact;
  CertifiedBounds b = bound(h, exact, scope);
  if (!exact.undecided()) {
    b.tightest = exact.tightest();
    return b;
  }
  Enclosing enclosing;
  b = bound(h, enclosing, scope);
  b.tightest = false;
  return b;
}

}  // namespace

IntervalParameterSet IntervalParameterSet::points(const ParameterSet& parameters) {
  IntervalParameterSet set;
  set.lower_ = parameters;
  set.upper_ = parameters;
  return set;
}

bool IntervalParameterSet::set(std::string_view key, Interval value) {
  const auto field = parameter_field(key);
  if (!field) return false;
  lower_.*field = value.lo;
  upper_.*field = value.hi;
  return true;
}

Result<CertifiedBounds> certified_bounds(const IntervalParameterSet& parameters) {
  const auto hull = certified_hull(parameters);
  if (!hull.ok()) return InputError{hull.error()};
  return bound(hull.value(), Scope::everything);
}

Result<Band> certified_sweep_band(const IntervalParameterSet& parameters, const SweepRange& range) {
  IntervalParameterSet at_zero = parameters;
  at_zero.set("aDes", 0.0);
  const auto hull = certified_hull(at_zero);
  if (!hull.ok()) return InputError{hull.error()};
  // The plain band checks the range and supplies the requests.
  const auto plain =
      sweep_band(resolve_family(parameters.lower()).value(), *parameters.lower().velocity, range);
  if (!plain.ok()) return plain;

  Band band = plain.value();
  band.selected.clear();
  Hull h = hull.value();
  for (std::size_t i = 0; i < band.a_des.size(); ++i) {
    h.a_des = Interval{band.a_des[i], band.a_des[i]};
    const Interval a = bound(h, Scope::acceleration).acceleration;
    band.a_min[i] = a.lo;
    band.a_max[i] = a.hi;
  }
  return band;
}

}  // namespace accel
