// A floating-point filter in front of expansion.hpp: the sign of a short sum
// of products, and the floor and ceiling of a quotient of such sums, from
// plain and compensated double arithmetic with rigorous a-priori error
// bounds. It answers only when the bound proves the answer, and only where
// the exact path would have answered too, so callers that ask the exact path
// whenever the filter declines get exactly its results, only sooner.
//
// Window. Every nonzero factor and every nonzero rounded product must lie in
// [2^-900, 2^900] in magnitude (expansion.hpp's window), else the filter
// declines. There a product rounds with relative error <= u = 2^-53 (no
// underflow), TwoProduct is error-free, sums of 16 terms cannot overflow, and
// the exact path always succeeds (its products span at most 2^1800).
//
// Sign of S = sum_i x_i y_i over n <= 16 terms. h_i = fl(x_i y_i), so
// x_i y_i = h_i + r_i with |r_i| <= u |h_i|; H = sum |h_i|, and A = fl(H)
// summed in order, so H <= (1 + gamma_(n-1)) A, gamma_k = k u / (1 - k u).
//  1. Plain: s = the rounded sum of the h_i in order. Recursive summation
//     errs by at most gamma_(n-1) H, and the r_i add u H: |s - S| <= gamma_n H
//     <= gamma_n (1 + gamma_(n-1)) A < 2^-48 A. So |s| > 2^-48 A proves that S
//     is nonzero with the sign of s (A >= 2^-900, so 2^-48 A is exact).
//  2. Compensated (Ogita, Rump and Oishi's Dot2): r_i exactly by TwoProduct;
//     the h_i are TwoSummed into a running p, with errors q_i, so that
//     S = p + E exactly for E = sum (q_i + r_i); c = the rounded sum of the
//     rounded q_i + r_i; res = fl(p + c). Then |q_i| <= u |p_i| gives
//     sum |q_i| <= gamma_(n-1) H, with sum |r_i| <= u H that is
//     |c - E| <= gamma_n (gamma_(n-1) + u) H <= gamma_n^2 H, and the last
//     rounding adds u |res|: |res - S| <= u |res| + gamma_n^2 H. So the sign
//     of res is that of S once |res| (1 - u) > gamma_n^2 (1 + gamma_(n-1)) A,
//     which for n <= 16 is below 2^-98 (1 + 2^-47) A: |res| > B with
//     B >= 2^-96 A suffices. Every step uses only that a product is rounded
//     or split exactly (the window) and that an addition errs by at most u
//     times its result, which also holds where that result is subnormal (it
//     is then exact). Underflow of the bound itself: B is fl(2^-96 A) +
//     2^-1074, at least 2^-96 A even where 2^-96 A is subnormal and rounding
//     it lost up to 2^-1075. An exact zero is never proven this way (unless
//     every term has a zero factor); the exact path decides it.
//
// Quotient floor(n/d), ceil(n/d) for an exactly positive d = d_1 + d_2 (the
// remainder test). q = fl(fl(n)/fl(d)), from the compensated n. The sign of
// the remainder n - q d, a sum of the terms of n and of -q d_k, says on which
// side of q the exact n/d lies; say above, and let q' = next_up(q), g = q' - q.
// Then q < n/d < q' if n - q d < g d, proven directly when
// |res| (1 + 2^-40) + 2B < g fl(d) (1 - 2^-40) (as |S| <= (1 + u)|res| + B/2
// and d >= fl(d)(1 - u); the factors absorb the test's own roundings), else
// by the sign of n - q' d, whose extra terms -g d_k are exact (g is a power
// of two and the product normal, as |q d_k| >= 2^-900). The answer is then
// [q, q']; symmetrically below. If q was more than one ulp off, one
// refinement q + fl(res / fl(d)) is tried, and then the filter declines.
// Two cases stay inside the filter, by exact evaluation where it is cheap
// (inside the window expansion.hpp needs no scaling):
//  - a remainder whose sign the bound does not prove (an exact quotient has
//    a zero one) gets its exact sign from expansion.hpp;
//  - a numerator that cancels to below 2^-40 of its terms (near a kink of
//    the band) has too few correct bits for the guess and remainders below
//    the bound, so its cascade is rebuilt from the compressed expansion of
//    its products: exact doubles, whose sum is n, and whose magnitudes are
//    those of n (the bound's absolute term covers any that are subnormal).
// The answers are q or a neighbour, within one ulp of n/d and inside the
// window, so the exact path's own remainder tests (within a few ulps of
// n/d) stay inside the range where it succeeds.
//
// Callers may vouch for the window of products they know (certified.cpp
// does when every input lies within [2^-450, 2^450], so that products of
// two inputs lie inside); the remainders' products, with q, are checked.
//
// Sizes. n holds at most 4 products (certified.cpp counts them) and d 2
// terms; a shift of n (n - s d) adds 2. A remainder and its step add 2 + 2,
// so at most 4 + 2 + 2 + 2 = 10 terms, and a numerator rebuilt from its
// expansion (two components a product) at most 2 (4 + 2) + 2 + 2 = 16.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>

#include "accel/bounds.hpp"
#include "expansion.hpp"

namespace accel::filter {

// The most terms one compensated sum may hold (the constants above assume it).
inline constexpr std::size_t kMaxTerms = 16;

// Dot2 of the comment above, one term at a time, so that a remainder can
// extend a numerator's cascade instead of starting over.
class Cascade {
 public:
  // Adds x y; false outside the window or beyond kMaxTerms, and the cascade
  // then must not be used.
  bool add(double x, double y) { return exact::within_window(x, y, x * y) && add_inside(x, y); }
  // add() for a term known to lie inside the window.
  bool add_inside(double x, double y) {
    if (x == 0 || y == 0) return true;
    // A factor 1 (a plain summand) needs no splitting: the product is exact.
    if (y == 1) return add(exact::TwoTerms{x, 0});
    return add(exact::two_product(x, y));
  }
  // Subtracts q d_k for each term of d, the factors inside the window (the
  // products are checked). q is split once for all.
  bool subtract_multiple(double q, std::span<const double> d) {
    const auto [q_hi, q_lo] = exact::split(q);
    for (const double term : d) {
      if (term == 0) continue;
      const double p = q * term;
      if (!exact::within_window(std::fabs(p))) return false;
      const auto [t_hi, t_lo] = exact::split(term);
      // Dekker's TwoProduct, as exact::two_product, with q's split shared.
      const double error = ((q_hi * t_hi - p) + q_hi * t_lo + q_lo * t_hi) + q_lo * t_lo;
      if (!add(exact::TwoTerms{-p, -error})) return false;
    }
    return true;
  }
  // Adds a term the caller knows to be exact, such as a normal power-of-two
  // multiple of a double.
  bool add_exact(double t) { return t == 0 || add(exact::TwoTerms{t, 0}); }

  [[nodiscard]] bool empty() const { return count_ == 0; }
  [[nodiscard]] double value() const { return sum_ + errors_; }
  // The rounded sum of the terms' magnitudes (A above).
  [[nodiscard]] double magnitude() const { return magnitude_; }
  // The sign of the exact sum, where the bound proves it.
  [[nodiscard]] std::optional<int> sign() const;
  // Whether the bound proves |exact sum| < limit, for a limit >= 2^-1000.
  [[nodiscard]] bool below(double limit) const;

 private:
  bool add(exact::TwoTerms term) {
    if (count_ == kMaxTerms) return false;
    const auto [s, error] = exact::two_sum(sum_, term.hi);
    sum_ = s;
    errors_ += error + term.lo;
    magnitude_ += std::fabs(term.hi);
    ++count_;
    return true;
  }

  double sum_ = 0;        // p
  double errors_ = 0;     // c
  double magnitude_ = 0;  // A
  std::size_t count_ = 0;
};

// Whether every term of a sum is known to lie inside the window (a caller
// may vouch for it, e.g. when each factor is within exact::within_half_window),
// or must be checked.
enum class Window { check, vouched };

// A numerator that cancels to below 2^-40 of its terms leaves its rounded
// value too few correct bits for a quotient's guess, and its remainders too
// small for the bound; the compressed exact expansion of its products (exact
// values, so Cascade::add_exact terms) restores both. False outside the
// window, where there is none.
bool settle(Cascade& cascade, std::span<const exact::Product> products);

// A numerator evaluated once, for quotients by several denominators.
class Numerator {
 public:
  // The most products of a numerator: T0 + W v + d in certified.cpp.
  static constexpr std::size_t kMaxTerms = 4;

  Numerator() = default;
  // N's products: for the exact path where the filter declines.
  template <std::size_t N>
  Numerator(const exact::ProductSum<N>& n, Window window) : products_(n) {
    static_assert(N <= kMaxTerms);
    static_assert(2 * (kMaxTerms + 2) + 2 + 2 <= filter::kMaxTerms,
                  "n and a shift as an expansion, -q d and a step of it");
    for (const auto [x, y] : n) {
      usable_ =
          usable_ && (window == Window::vouched ? cascade_.add_inside(x, y) : cascade_.add(x, y));
    }
    usable_ = usable_ && settle(cascade_, products_);
  }

  [[nodiscard]] const exact::ProductSum<kMaxTerms>& products() const { return products_; }
  // [floor, ceil] of (n - shift d)/d = n/d - shift for an exactly positive d,
  // or nullopt.
  template <std::size_t M>
  [[nodiscard]] std::optional<Interval> quotient(const exact::DoubleSum<M>& d,
                                                 double shift = 0) const {
    static_assert(M <= 2);
    if (!usable_) return std::nullopt;
    return quotient_of(d, shift);
  }

  // min(floor(n/d_small), floor(n/d_large)) (Extreme::least), or
  // max(ceil(n/d_small), ceil(n/d_large)) (greatest), for exactly positive
  // d_small <= d_large, or nullopt. n/d is monotone in d with the sign of n,
  // so one quotient gives it; the other is checked to be one the exact path
  // would evaluate too (within a few ulps of the first times the ratio of the
  // d, inside the window with a margin).
  enum class Extreme { least, greatest };
  template <std::size_t M>
  [[nodiscard]] std::optional<double> extreme(Extreme which, const exact::DoubleSum<M>& d_small,
                                              const exact::DoubleSum<M>& d_large) const {
    static_assert(M <= 2);
    if (!usable_) return std::nullopt;
    return extreme_of(which, d_small, d_large);
  }

 private:
  // -factor d_k for the terms of d, as products.
  [[nodiscard]] static exact::ProductSum<2> times(double factor, std::span<const double> d);
  [[nodiscard]] std::optional<Interval> quotient_of(std::span<const double> d, double shift) const;
  [[nodiscard]] std::optional<double> extreme_of(Extreme which, std::span<const double> d_small,
                                                 std::span<const double> d_large) const;
  // The sign of n - shift d - q d exactly, where the bound did not prove it
  // (inside the window the exact path needs no scaling).
  [[nodiscard]] std::optional<int> exact_remainder_sign(double q, std::span<const double> d,
                                                        double shift) const;

  exact::ProductSum<kMaxTerms> products_;
  Cascade cascade_;
  bool usable_ = true;
};

std::optional<int> sign_of(std::span<const exact::Product> sum);

// The exact sign of the sum, or nullopt when the filter cannot prove it.
template <std::size_t N>
std::optional<int> sign(const exact::ProductSum<N>& sum) {
  static_assert(N <= kMaxTerms);
  return filter::sign_of(sum);
}

}  // namespace accel::filter
