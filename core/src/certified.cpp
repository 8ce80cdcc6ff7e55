#include "accel/certified.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "accel/decimal_text.hpp"
#include "accel/number_text.hpp"
#include "expansion.hpp"
#include "filter.hpp"
#include "messages.hpp"
#include "validation.hpp"

namespace accel {
namespace {

using exact::DoubleSum;
using exact::Product;
using exact::ProductSum;

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();

// An endpoint of the model box (e.g. J_min) as it varies with the inputs
// over their intervals: its least and its greatest value, exact sums of at
// most N inputs.
template <std::size_t N>
struct EndRange {
  DoubleSum<N> min;
  DoubleSum<N> max;
};

// A variable of the model box: J, W or d between its two endpoints.
template <std::size_t N>
struct BoxRange {
  EndRange<N> lo;
  EndRange<N> hi;
};

// The certified box. N = T0 + W v + d (see certified.hpp); the box's hull is
// [inertia.lo.min, inertia.hi.max] and so on. The capacities count the terms
// (Jhat - rJ, Bhat - B_max, -D), so that the sums built from them below have
// capacities known at compile time: N is T0 (1 product) + W v (2) + d (1) = 4.
struct Hull {
  BoxRange<2> inertia;
  BoxRange<2> damping;
  BoxRange<2> w;
  BoxRange<1> disturbance;
  Interval velocity;
  Interval j_hat;
  Interval b_hat;
  std::optional<Interval> a_des;  // the nominal command: T0 = Jhat a_des
  Interval torque;                // otherwise T0 = tau
  bool points;                    // every input a single double
  // Every input within exact::within_half_window, so that every product of
  // two inputs lies inside the filter's window and need not be checked.
  bool moderate;
};

using Field = std::optional<double> ParameterSet::*;
struct Term {
  double sign;  // +1 or -1
  Field parameter;
};

// sum(sign * parameter) over the terms, lo and hi holding every parameter at
// its lower and upper end: least with each parameter at the end its sign
// makes least, and greatest at the other ends.
template <std::size_t N, class... Terms>
EndRange<N> end_range(const ParameterSet& lo, const ParameterSet& hi, Terms... terms) {
  const auto at = [&](const Term& t, bool least) {
    return t.sign * *(((t.sign > 0) == least ? lo : hi).*t.parameter);
  };
  using Sum = DoubleSum<sizeof...(Terms)>;
  return {Sum{at(terms, true)...}, Sum{at(terms, false)...}};
}

// lo and hi hold every parameter at its lower and upper end, validated.
Hull hull_of(const ParameterSet& lo, const ParameterSet& hi) {
  const auto sum = [&](auto... terms) { return end_range<2>(lo, hi, terms...); };
  const auto single = [&](Term term) { return end_range<1>(lo, hi, term); };
  using P = ParameterSet;
  Hull h{};
  const bool half_widths = lo.r_j.has_value();
  h.j_hat = {*lo.j_hat, *hi.j_hat};
  h.b_hat = {*lo.b_hat, *hi.b_hat};
  h.velocity = {*lo.velocity, *hi.velocity};
  if (half_widths) {
    h.inertia = {sum(Term{1, &P::j_hat}, Term{-1, &P::r_j}),
                 sum(Term{1, &P::j_hat}, Term{1, &P::r_j})};
    h.damping = {sum(Term{1, &P::b_hat}, Term{-1, &P::r_b}),
                 sum(Term{1, &P::b_hat}, Term{1, &P::r_b})};
    h.disturbance = {single({-1, &P::d_max}), single({1, &P::d_max})};
  } else {
    h.inertia = {sum(Term{1, &P::j_min}), sum(Term{1, &P::j_max})};
    h.damping = {sum(Term{1, &P::b_min}), sum(Term{1, &P::b_max})};
    h.disturbance = {single({1, &P::d_min}), single({1, &P::d_max})};
  }
  if (!lo.a_des) {  // W = -B
    h.torque = {*lo.torque, *hi.torque};
    h.w = half_widths ? BoxRange<2>{sum(Term{-1, &P::b_hat}, Term{-1, &P::r_b}),
                                    sum(Term{-1, &P::b_hat}, Term{1, &P::r_b})}
                      : BoxRange<2>{sum(Term{-1, &P::b_max}), sum(Term{-1, &P::b_min})};
  } else {
    h.a_des = Interval{*lo.a_des, *hi.a_des};
    // W = Bhat - B; with half-widths B = Bhat + s rB, so W = -s rB exactly.
    h.w = half_widths ? BoxRange<2>{sum(Term{-1, &P::r_b}), sum(Term{1, &P::r_b})}
                      : BoxRange<2>{sum(Term{1, &P::b_hat}, Term{-1, &P::b_max}),
                                    sum(Term{1, &P::b_hat}, Term{-1, &P::b_min})};
  }
  h.points = true;
  h.moderate = true;
  for (const ParameterName& name : parameter_names()) {
    const auto& l = lo.*name.field;
    const auto& u = hi.*name.field;
    h.points = h.points && l == u;
    h.moderate =
        h.moderate && (!l || (exact::within_half_window(*l) && exact::within_half_window(*u)));
  }
  return h;
}

// Every parameter the same double, zeros' signs included (error messages
// print them).
bool same_bits(const ParameterSet& a, const ParameterSet& b) {
  return std::all_of(parameter_names().begin(), parameter_names().end(),
                     [&](const ParameterName& n) {
                       const auto& x = a.*n.field;
                       const auto& y = b.*n.field;
                       return x.has_value() == y.has_value() &&
                              (!x || (*x == *y && std::signbit(*x) == std::signbit(*y)));
                     });
}

Result<Hull> certified_hull(const IntervalParameterSet& p) {
  for (const ParameterName& name : parameter_names()) {
    const auto& lo = p.lower().*name.field;
    const auto& hi = p.upper().*name.field;
    if (lo && *lo > *hi) {
      return InputError{std::string(name.key) + " must be an interval with lo <= hi, got [" +
                            shortest_text(*lo) + ", " + shortest_text(*hi) + "]",
                        {std::string(name.key)}};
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
  // Point inputs make the three corners one: each distinct one is checked once.
  const std::array<const ParameterSet*, 3> corners{&p.lower(), &widest, &p.upper()};
  for (auto corner = corners.begin(); corner != corners.end(); ++corner) {
    const auto same = [&](const ParameterSet* earlier) { return same_bits(*earlier, **corner); };
    if (std::any_of(corners.begin(), corner, same)) continue;
    const auto checked = validation::resolve_case(messages::Inputs(**corner, &p.typed_texts()));
    if (!checked.ok()) return checked.input_error();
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
  template <std::size_t N>
  Interval sum(const DoubleSum<N>& terms) const {
    Interval s{0, 0};
    for (const double t : terms) s = {add_down(s.lo, t), add_up(s.hi, t)};
    return s;
  }
  template <std::size_t N>
  Interval times(const DoubleSum<N>& terms, double y) const {
    if (y == 0) return {0, 0};
    const Interval x = sum(terms);
    return y > 0 ? Interval{next_down(x.lo * y), next_up(x.hi * y)}
                 : Interval{next_down(x.hi * y), next_up(x.lo * y)};
  }
  template <std::size_t N>
  Interval products(const ProductSum<N>& terms) const {
    Interval s{0, 0};
    for (const auto [x, y] : terms) s = plus(s, times(DoubleSum<1>{x}, y));
    return s;
  }
  Interval plus(Interval a, Interval b) const { return {add_down(a.lo, b.lo), add_up(a.hi, b.hi)}; }
  // A numerator needs no preparing here (Exact's does).
  Interval numerator(Interval n) const { return n; }
  Interval min(Interval a, Interval b) const {
    return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
  }
  Interval max(Interval a, Interval b) const {
    return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
  }
  // Bounds on n/J - shift for J > 0; picking the J end by sign avoids inf/inf.
  template <std::size_t M>
  double down(Interval n, const DoubleSum<M>& inertia, double shift = 0) const {
    const Interval j = sum(inertia);
    return add_down(next_down(n.lo >= 0 ? n.lo / j.hi : n.lo / j.lo), -shift);
  }
  template <std::size_t M>
  double up(Interval n, const DoubleSum<M>& inertia, double shift = 0) const {
    const Interval j = sum(inertia);
    return add_up(next_up(n.hi >= 0 ? n.hi / j.lo : n.hi / j.hi), -shift);
  }
  double down(Interval n) const { return down(n, DoubleSum<1>{1.0}); }
  double up(Interval n) const { return up(n, DoubleSum<1>{1.0}); }
  // Both bounds on n/J.
  template <std::size_t M>
  Interval enclose(Interval n, const DoubleSum<M>& inertia) const {
    return {down(n, inertia), up(n, inertia)};
  }
  // The least lower and the greatest upper bound on n/J over J's two ends.
  template <std::size_t M>
  double least_down(Interval n, const EndRange<M>& inertia) const {
    return std::min(down(n, inertia.min), down(n, inertia.max));
  }
  template <std::size_t M>
  double greatest_up(Interval n, const EndRange<M>& inertia) const {
    return std::max(up(n, inertia.min), up(n, inertia.max));
  }
};

// Exact values held as product sums; comparisons by exact signs, quotients by
// the remainder test, each first asked of the filter (filter.hpp), which
// answers only where the exact path would give the same answer. A quotient
// that cannot be evaluated exactly falls back to Enclosing; a comparison that
// cannot be decided marks the whole run undecided.
class Exact {
 public:
  // moderate: Hull::moderate, so that the products of inputs need no checks;
  // undecided: as carried over from terms already evaluated.
  explicit Exact(bool moderate, bool undecided = false)
      : inputs_inside_(moderate), undecided_(undecided) {}

  template <std::size_t N>
  ProductSum<N> sum(const DoubleSum<N>& terms) const {
    return times(terms, 1);
  }
  template <std::size_t N>
  ProductSum<N> times(const DoubleSum<N>& terms, double y) const {
    return terms.map([y](double t) { return Product{t, y}; });
  }
  template <std::size_t A, std::size_t B>
  ProductSum<A + B> plus(const ProductSum<A>& a, const ProductSum<B>& b) const {
    return a.concat(b);
  }
  // A numerator as the filter evaluates it, once for the two to four
  // quotients it enters. Its products are of inputs.
  template <std::size_t N>
  filter::Numerator numerator(const ProductSum<N>& n) const {
    return {n, inputs_inside_ ? filter::Window::vouched : filter::Window::check};
  }
  template <std::size_t N>
  ProductSum<N> min(const ProductSum<N>& a, const ProductSum<N>& b) {
    return sign_of_difference(b, a) < 0 ? b : a;
  }
  template <std::size_t N>
  ProductSum<N> max(const ProductSum<N>& a, const ProductSum<N>& b) {
    return sign_of_difference(b, a) > 0 ? b : a;
  }
  // The largest double <= n/J - shift, and the smallest >=, for J > 0.
  template <std::size_t M>
  double down(const filter::Numerator& n, const DoubleSum<M>& inertia, double shift = 0) {
    if (const auto q = n.quotient(inertia, shift)) return q->lo;
    return exact_down(n.products(), inertia, shift);
  }
  template <std::size_t M>
  double up(const filter::Numerator& n, const DoubleSum<M>& inertia, double shift = 0) {
    if (const auto q = n.quotient(inertia, shift)) return q->hi;
    return exact_up(n.products(), inertia, shift);
  }
  double down(const filter::Numerator& n) { return down(n, DoubleSum<1>{1.0}); }
  double up(const filter::Numerator& n) { return up(n, DoubleSum<1>{1.0}); }
  // {down(n, J), up(n, J)}, from one filtered quotient.
  template <std::size_t M>
  Interval enclose(const filter::Numerator& n, const DoubleSum<M>& inertia) {
    if (const auto q = n.quotient(inertia)) return *q;
    return {exact_down(n.products(), inertia, 0), exact_up(n.products(), inertia, 0)};
  }
  // min(down(n, J.min), down(n, J.max)) and max(up(...), up(...)): J.min <=
  // J.max, so the sign of n picks the end, and the filter needs one quotient.
  template <std::size_t M>
  double least_down(const filter::Numerator& n, const EndRange<M>& inertia) {
    using enum filter::Numerator::Extreme;
    if (const auto q = n.extreme(least, inertia.min, inertia.max)) return *q;
    return std::min(down(n, inertia.min), down(n, inertia.max));
  }
  template <std::size_t M>
  double greatest_up(const filter::Numerator& n, const EndRange<M>& inertia) {
    using enum filter::Numerator::Extreme;
    if (const auto q = n.extreme(greatest, inertia.min, inertia.max)) return *q;
    return std::max(up(n, inertia.min), up(n, inertia.max));
  }

  [[nodiscard]] bool undecided() const { return undecided_; }
  [[nodiscard]] bool tightest() const { return tightest_; }

 private:
  // n - shift J, whose quotient by J is n/J - shift.
  template <std::size_t N, std::size_t M>
  static ProductSum<N + M> shifted(const ProductSum<N>& n, const DoubleSum<M>& inertia,
                                   double shift) {
    if (shift == 0) return n;
    return n.concat(inertia.map([shift](double j) { return Product{-shift, j}; }));
  }
  template <std::size_t N, std::size_t M>
  double exact_down(const ProductSum<N>& n, const DoubleSum<M>& inertia, double shift) {
    if (const auto q = exact::floor_quotient(shifted(n, inertia, shift), inertia)) return *q;
    tightest_ = false;
    return fallback_.down(fallback_.products(n), inertia, shift);
  }
  template <std::size_t N, std::size_t M>
  double exact_up(const ProductSum<N>& n, const DoubleSum<M>& inertia, double shift) {
    if (const auto q = exact::ceil_quotient(shifted(n, inertia, shift), inertia)) return *q;
    tightest_ = false;
    return fallback_.up(fallback_.products(n), inertia, shift);
  }

  template <std::size_t N>
  int sign_of_difference(const ProductSum<N>& a, const ProductSum<N>& b) {
    // Outside the window the exact path may fail, and must be asked, so
    // that a run it cannot decide is undecided as it always was.
    std::optional<int> s;
    if (inputs_inside_ || (exact::within_window(a) && exact::within_window(b))) {
      s = sign_of_corners(a, b);  // corners are products of inputs
    }
    if (!s) s = exact::sign(a.concat(b.map(negated)));
    if (!s) undecided_ = true;
    return s.value_or(0);
  }
  // sign(a - b) for bilinear corners, sums X y of a DoubleSum X and one y
  // each, inside the window (so the exact path decides what the filter does
  // not). Corners share a factor: X y_a - X y_b = (y_a - y_b) sum X, and
  // X_a y - X_b y = (sum X_a - sum X_b) y. Taking it out leaves a sum of
  // doubles: decided by comparisons for up to two terms, else nearly always
  // by the plain filter, where the products of interval ends an ulp apart
  // would need the compensated stage.
  template <std::size_t N>
  static std::optional<int> sign_of_corners(const ProductSum<N>& a, const ProductSum<N>& b) {
    if constexpr (N == 1) {  // x_a y_a - x_b y_b, the request's corners
      const auto [x_a, y_a] = a[0];
      const auto [x_b, y_b] = b[0];
      if (x_a == x_b) return sign(y_a - y_b) * sign(x_a);
      if (y_a == y_b) return sign(x_a - x_b) * sign(y_a);
    }
    const auto one_y = [](const ProductSum<N>& s) {
      return !s.empty() &&
             std::all_of(s.begin(), s.end(), [&](Product p) { return p.y == s[0].y; });
    };
    if (!one_y(a) || !one_y(b)) return sign_of_sum(a.concat(b.map(negated)));
    const double y_a = a[0].y;
    const double y_b = b[0].y;
    const auto x_of = [](Product p) { return p.x; };
    if (std::equal(a.begin(), a.end(), b.begin(), b.end(),
                   [](Product p, Product q) { return p.x == q.x; })) {
      return y_a == y_b ? 0 : times(sign(y_a - y_b), sign_of_doubles(a.map(x_of)));
    }
    if (y_a != y_b) return sign_of_sum(a.concat(b.map(negated)));
    return times(sign(y_a), sign_of_doubles(a.map(x_of).concat(b.map(negated_x))));
  }
  // The exact sign of a sum of doubles inside the window. Rounding keeps the
  // sign of a sum of two doubles (a tiny one is exact).
  template <std::size_t N>
  static std::optional<int> sign_of_doubles(const DoubleSum<N>& x) {
    if (x.size() == 1) return sign(x[0]);
    if (x.size() == 2) return sign(x[0] + x[1]);
    return sign_of_sum(x.map([](double t) { return Product{t, 1}; }));
  }
  // The exact sign of a sum inside the window.
  template <std::size_t N>
  static std::optional<int> sign_of_sum(const ProductSum<N>& sum) {
    if (const auto s = filter::sign(sum)) return s;
    return exact::sign(sum);
  }
  static int sign(double x) { return (x > 0) - (x < 0); }
  static std::optional<int> times(int factor, std::optional<int> s) {
    return s ? std::optional<int>(factor * *s) : s;
  }
  static double negated_x(Product p) { return -p.x; }
  static Product negated(Product p) { return {-p.x, p.y}; }

  Enclosing fallback_;
  bool inputs_inside_;
  bool undecided_ = false;
  bool tightest_ = true;
};

// The extremes of x y over x in [x_lo, x_hi], y in y_range: at the corners.
template <class Arithmetic, std::size_t N>
auto bilinear_range(Arithmetic& a, const DoubleSum<N>& x_lo, const DoubleSum<N>& x_hi,
                    Interval y_range) {
  auto lo = a.times(x_lo, y_range.lo);
  auto hi = lo;
  for (const auto& corner :
       {a.times(x_lo, y_range.hi), a.times(x_hi, y_range.lo), a.times(x_hi, y_range.hi)}) {
    lo = a.min(lo, corner);
    hi = a.max(hi, corner);
  }
  return std::pair{lo, hi};
}

// A band needs only the acceleration range.
enum class Scope { acceleration, everything };

// The terms of N in W v. They depend on the box and the velocity only, not on
// the request, so a band evaluates them once for all its points.
template <class Arithmetic>
struct VelocityTerms {
  using Corner =
      decltype(std::declval<Arithmetic&>().times(std::declval<const DoubleSum<2>&>(), 0.0));
  // The least and greatest W v over the hull of W: in the least N_min and
  // the greatest N_max.
  std::pair<Corner, Corner> hull;
  // The other extremes (interval inputs only) bound max over inputs of
  // min(W_lo v, W_hi v) by min(max W_lo v, max W_hi v), which is exact when
  // v has one sign: in the greatest N_min, and likewise in the least N_max.
  Corner in_greatest_n_min;
  Corner in_least_n_max;
};

template <class Arithmetic>
VelocityTerms<Arithmetic> velocity_terms(const Hull& h, Arithmetic& a) {
  VelocityTerms<Arithmetic> t;
  t.hull = bilinear_range(a, h.w.lo.min, h.w.hi.max, h.velocity);
  if (!h.points) {
    const auto w_lo_v = bilinear_range(a, h.w.lo.min, h.w.lo.max, h.velocity);
    const auto w_hi_v = bilinear_range(a, h.w.hi.min, h.w.hi.max, h.velocity);
    t.in_greatest_n_min = a.min(w_lo_v.second, w_hi_v.second);
    t.in_least_n_max = a.max(w_lo_v.first, w_hi_v.first);
  }
  return t;
}

// The lesson's bound over the hull, in either arithmetic, with the velocity
// terms of the same hull.
template <class Arithmetic>
CertifiedBounds bound(const Hull& h, Arithmetic& a, const VelocityTerms<Arithmetic>& wv,
                      Scope scope) {
  using One = DoubleSum<1>;
  const auto [t0_min, t0_max] = h.a_des
                                    ? bilinear_range(a, One{h.j_hat.lo}, One{h.j_hat.hi}, *h.a_des)
                                    : std::pair{a.sum(One{h.torque.lo}), a.sum(One{h.torque.hi})};
  // N_min and N_max as they vary with the inputs (see VelocityTerms), each
  // T0 + W v + d, prepared once for the quotients it enters.
  const auto numerator = [&](const auto& t0, const auto& w_v, const auto& d) {
    return a.numerator(a.plus(a.plus(t0, w_v), a.sum(d)));
  };
  using Value = decltype(numerator(t0_min, wv.hull.first, h.disturbance.lo.min));
  std::pair<Value, Value> n_min{numerator(t0_min, wv.hull.first, h.disturbance.lo.min), {}};
  std::pair<Value, Value> n_max{{}, numerator(t0_max, wv.hull.second, h.disturbance.hi.max)};
  if (h.points) {
    n_min.second = n_min.first;
    n_max.first = n_max.second;
  } else {
    n_min.second = numerator(t0_max, wv.in_greatest_n_min, h.disturbance.lo.max);
    n_max.first = numerator(t0_min, wv.in_least_n_max, h.disturbance.hi.min);
  }

  CertifiedBounds b{};
  if (scope == Scope::everything) {
    if (h.a_des) {
      const auto [bv_min, bv_max] = bilinear_range(a, One{h.b_hat.lo}, One{h.b_hat.hi}, h.velocity);
      b.torque = {a.down(a.numerator(a.plus(t0_min, bv_min))),
                  a.up(a.numerator(a.plus(t0_max, bv_max)))};
    } else {
      b.torque = h.torque;
    }
    b.numerator_ends = {{a.down(n_min.first), a.up(n_min.second)},
                        {a.down(n_max.first), a.up(n_max.second)}};
    b.numerator = {b.numerator_ends.min.lo, b.numerator_ends.max.hi};
  }

  // floor and ceil are monotone: the extreme floors and ceils of the
  // candidates are those of the exact a_min and a_max.
  b.acceleration = {kInf, -kInf};
  int index = 0;
  for (const End n : {End::min, End::max}) {
    for (const End j : {End::min, End::max}) {
      const auto& [n_least, n_greatest] = n == End::min ? n_min : n_max;
      const EndRange<2>& inertia = j == End::min ? h.inertia.lo : h.inertia.hi;
      // N/J over N in [n_least, n_greatest] and J in inertia, J > 0.
      const Interval value =
          h.points ? a.enclose(n_least, inertia.min)
                   : Interval{a.least_down(n_least, inertia), a.greatest_up(n_greatest, inertia)};
      b.candidates[index++] = {n, j, value, false, false};
      b.acceleration = {std::min(b.acceleration.lo, value.lo),
                        std::max(b.acceleration.hi, value.hi)};
    }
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
  // a_min is the least candidate, so at most the least candidate's upper
  // end; a_max likewise at least the greatest lower end.
  b.acceleration_ends = {{b.acceleration.lo, min_hi}, {max_lo, b.acceleration.hi}};

  // a_max - a_des and a_des - a_min, at their largest: a_max is N_max/J at
  // the hull's N_max and one of its J ends, a_min likewise.
  if (scope == Scope::everything && h.a_des) {
    double worst = -kInf;
    for (const DoubleSum<2>* j : {&h.inertia.lo.min, &h.inertia.hi.max}) {
      worst = std::max(
          {worst, a.up(n_max.second, *j, h.a_des->lo), -a.down(n_min.first, *j, h.a_des->hi)});
    }
    b.worst_error = worst;
    // Rounded to nearest, then one ulp down: below the exact difference. An
    // absolute value is at least 0 too.
    const double at_least = std::max({0.0, std::nextafter(max_lo - h.a_des->hi, -kInf),
                                      std::nextafter(h.a_des->lo - min_hi, -kInf)});
    b.worst_error_enclosure = Interval{at_least, worst};
  }
  return b;
}

// The bound over a hull at any request: the velocity terms are evaluated
// once, and each request (h with its own a_des or torque) then needs only the
// rest. certified_bounds goes through here too, so a band point is
// certified_bounds at its request, bit for bit.
class Bounder {
 public:
  explicit Bounder(const Hull& h) {
    Exact exact(h.moderate);
    velocity_ = velocity_terms(h, exact);
    velocity_undecided_ = exact.undecided();
  }

  // h is the hull given to the constructor but for the command, and its
  // moderate flag, which covers the command too.
  [[nodiscard]] CertifiedBounds at(const Hull& h, Scope scope) const {
    Exact exact(h.moderate, velocity_undecided_);
    CertifiedBounds b = bound(h, exact, velocity_, scope);
    if (!exact.undecided()) {
      b.tightest = exact.tightest();
      return b;
    }
    Enclosing enclosing;
    b = bound(h, enclosing, velocity_terms(h, enclosing), scope);
    b.tightest = false;
    return b;
  }

 private:
  VelocityTerms<Exact> velocity_;
  bool velocity_undecided_;
};

}  // namespace

IntervalParameterSet IntervalParameterSet::points(const ParameterSet& parameters) {
  IntervalParameterSet set;
  set.lower_ = parameters;
  set.upper_ = parameters;
  return set;
}

bool IntervalParameterSet::set(std::string_view key, Interval value) {
  const auto& names = parameter_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].key != key) continue;
    lower_.*names[i].field = value.lo;
    upper_.*names[i].field = value.hi;
    texts_[i].clear();
    return true;
  }
  return false;
}

namespace validation {

Result<Interval> decimal_parameter(std::string_view key, std::string_view text) {
  const std::vector<std::string> keys{std::string(key)};
  const auto value = decimal_interval(text);
  if (!value.ok()) return InputError{std::string(key) + ": " + value.error(), keys};
  // Every parameter must be finite; this says why a finite text is not.
  if (std::isinf(value.value().lo) || std::isinf(value.value().hi)) {
    // Named by its key, as the reading error above: which box form a dMax
    // belongs to is not known yet.
    return messages::beyond({keys[0], keys[0], std::string(text), std::nullopt, "", keys, true});
  }
  return value;
}

}  // namespace validation

std::optional<InputError> IntervalParameterSet::set_decimal(std::string_view key,
                                                            std::string_view text) {
  const auto value = validation::decimal_parameter(key, text);
  if (!value.ok()) return value.input_error();
  if (!set(key, value.value())) return InputError{"unknown parameter " + std::string(key), {}};
  const auto& names = parameter_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].key == key) texts_[i] = text;
  }
  return std::nullopt;
}

Result<CertifiedBounds> certified_bounds(const IntervalParameterSet& parameters) {
  const auto hull = certified_hull(parameters);
  if (!hull.ok()) return hull.input_error();
  const Hull& h = hull.value();
  CertifiedBounds b = Bounder(h).at(h, Scope::everything);
  // Each end is a sum of at most two doubles, so one outward rounding is the tightest.
  const Enclosing enclosing;
  const auto outward = [&](const auto& r) {
    return Interval{enclosing.sum(r.lo.min).lo, enclosing.sum(r.hi.max).hi};
  };
  const auto ends = [&](const auto& r) {
    return EnclosedEnds{{enclosing.sum(r.lo.min).lo, enclosing.sum(r.lo.max).hi},
                        {enclosing.sum(r.hi.min).lo, enclosing.sum(r.hi.max).hi}};
  };
  b.box = {outward(h.inertia), outward(h.damping), outward(h.disturbance),
           ends(h.inertia),    ends(h.damping),    ends(h.disturbance)};
  return b;
}

Result<Band> certified_sweep_band(const IntervalParameterSet& parameters, const SweepRange& range,
                                  const std::optional<JointModel>& selected) {
  IntervalParameterSet at_zero = parameters;
  at_zero.set("aDes", 0.0);
  const auto hull = certified_hull(at_zero);
  if (!hull.ok()) return hull.input_error();
  // The plain band's requests and lines, but not its ends: where those
  // overflow, the certified ends are still an enclosure (an infinity on the
  // outer side), as certified_bounds gives them.
  Band band;
  if (auto broken = band_lines(resolve_family(parameters.lower()).value(),
                               *parameters.lower().velocity, range, selected, band)) {
    return *broken;
  }
  band.a_min.resize(band.a_des.size());
  band.a_max.resize(band.a_des.size());
  Hull h = hull.value();
  const Bounder bounder(h);
  const bool moderate_box = h.moderate;  // with aDes = 0
  for (std::size_t i = 0; i < band.a_des.size(); ++i) {
    h.a_des = Interval{band.a_des[i], band.a_des[i]};
    h.moderate = moderate_box && exact::within_half_window(band.a_des[i]);
    const Interval a = bounder.at(h, Scope::acceleration).acceleration;
    band.a_min[i] = a.lo;
    band.a_max[i] = a.hi;
  }
  return band;
}

}  // namespace accel
