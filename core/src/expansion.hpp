// Exact signs and directed quotients of short sums of products of doubles,
// computed with error-free transformations in round-to-nearest only, so the
// same code gives the same bits natively and in WebAssembly (which has no
// rounding modes). Build with -ffp-contract=off and never with fast-math:
// a fused or reordered operation breaks the exactness of the transformations.
// This is the exact path; filter.hpp decides most questions faster and
// defers here when it cannot.
//
// Method. A product sum S = sum x_i y_i (a plain summand z is z * 1) is
// evaluated exactly into a nonoverlapping expansion:
//   1. Each product becomes hi + lo by Dekker's TwoProduct with Veltkamp's
//      split. Inside the window (below) that is done on x and y themselves.
//      Otherwise frexp splits each factor into a mantissa in [0.5, 1) and an
//      exponent, TwoProduct multiplies the mantissas, and all terms are
//      scaled by one power of two that puts the largest below 2^1000.
//   2. Shewchuk's grow-expansion adds the terms with TwoSum into an
//      expansion, and compress makes its largest component approximate the
//      sum to within one ulp.
// floor(n/d) for d > 0 is the double q with n - q d >= 0 > n - next_up(q) d.
// Both remainders are product sums, so their signs are exact. A guess from
// the leading components, within a few ulps, is stepped with nextafter until
// that holds; ceil(x) = -floor(-x).
//
// Proof sketch. (1) The window: every nonzero factor and every nonzero
// rounded product has magnitude in [2^-900, 2^900]. Then Veltkamp's split
// (2^27 + 1 times at most 2^900) cannot overflow, and every quantity in
// Dekker's algorithm is an integer multiple of ulp(x) ulp(y) > |x y| 2^-106,
// so of 2^-1006, with at most 53 significant bits: each operation that is
// exact in unbounded exponent range is exact here too, subnormal or not.
// Outside the window the mantissa products lie in [0.25, 1) and are
// multiples of 2^-106, far from overflow and underflow; the scaling is exact
// for a term not pushed below 2^-1074; scaling up is always exact, so a round
// trip back detects every inexact scaling, and evaluation then reports
// failure instead. Both ways give the same expansion up to one exact power of
// two (a sum that is subnormal in one is exact in both), so the same signs
// and guesses. (2) is exact: TwoSum is error-free barring overflow (also with
// subnormals), and 16 terms below 2^1000 cannot overflow. Grow-expansion and
// compress keep the expansion nonoverlapping, so its largest component
// outweighs the rest and gives the sign. The stepping loops keep q <= n/d
// (resp. test the next double), terminate because q moves monotonically
// through finitely many doubles, and end at floor(n/d); at -DBL_MAX with n/d
// still below, the answer is -inf, and at DBL_MAX with n/d above, DBL_MAX:
// never an infinity on the wrong side. Every operation is an IEEE basic
// operation in round to nearest, frexp or nextafter (exact), or ldexp where
// its result is checked or only a guess, so the results are the same bits on
// every conforming platform, WebAssembly included.
//
// Range. Evaluation succeeds whenever the exponents of the nonzero products
// in one sum span at most 1968: with the largest scaled to below 2^1000, the
// last bit of the smallest (2^-106 below its leading bit) stays above 2^-1074.
// Products of doubles of magnitude in [2^-490, 2^490], and any sum inside the
// window, always qualify; beyond, a failure is reported and the caller falls
// back.
//
// Sizes. No sum here allocates: each is a std::array with a count, its
// capacity part of its type, so that the capacities add up at compile time
// (certified.cpp counts them: a remainder n - q J of a shifted numerator has
// at most 4 + 2 + 2 products) and an expansion holds at most two components
// a product.
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <optional>
#include <span>

namespace accel::exact {

struct Product {
  double x;
  double y;
};

struct TwoTerms {
  double hi;
  double lo;
};

// a + b == hi + lo exactly for finite a, b whose sum does not overflow
// (Knuth's TwoSum; no branch on magnitudes, and exact with subnormals).
inline TwoTerms two_sum(double a, double b) {
  const double s = a + b;
  const double b_virtual = s - a;
  const double a_virtual = s - b_virtual;
  return {s, (a - a_virtual) + (b - b_virtual)};
}

// a == hi + lo with hi and lo of at most 26 significant bits (Veltkamp), for
// |a| < 2^996 so that the product with the splitter cannot overflow.
inline TwoTerms split(double a) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  const double hi = c - (c - a);
  return {hi, a - hi};
}

// a * b == hi + lo exactly (Dekker), where hi is the rounded product a * b,
// when both are mantissas from frexp or within_window(a, b, a * b) holds
// (see the proof sketch above).
inline TwoTerms two_product(double a, double b) {
  const double p = a * b;
  const auto [a_hi, a_lo] = split(a);
  const auto [b_hi, b_lo] = split(b);
  return {p, ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo};
}

// The window of magnitudes where the fast paths work on the doubles
// themselves: far from overflow (sums of 16 terms, the splitter) and far
// enough from underflow that TwoProduct is exact and the filter's bounds
// stay normal. The false for NaN and infinities is deliberate.
inline constexpr double kWindowLow = 0x1p-900;
inline constexpr double kWindowHigh = 0x1p900;
inline bool within_window(double magnitude) {
  return magnitude >= kWindowLow && magnitude <= kWindowHigh;
}
// Zero, or a magnitude whose product with any other such lies in the window.
inline bool within_half_window(double x) {
  return x == 0 || (std::fabs(x) >= 0x1p-450 && std::fabs(x) <= 0x1p450);
}
// x y = product (rounded) is an exactly evaluable term: zero, or both factors
// and the product inside the window.
inline bool within_window(double x, double y, double product) {
  return x == 0 || y == 0 ||
         (within_window(std::fabs(x)) && within_window(std::fabs(y)) &&
          within_window(std::fabs(product)));
}

// A sum of at most N terms held unevaluated, without allocation.
template <class T, std::size_t N>
class FixedSum {
 public:
  FixedSum() = default;
  template <class... Terms>
  requires(sizeof...(Terms) >= 1 && sizeof...(Terms) <= N && (std::same_as<Terms, T> && ...))
      FixedSum(Terms... terms)
      : terms_{terms...}, size_(sizeof...(Terms)) {}
  // The first count terms of an array of the capacity.
  FixedSum(const std::array<T, N>& terms, std::size_t count)
      : terms_(terms), size_(count < N ? count : N) {}
  // A sum of fewer terms, in a sum that may hold more.
  template <std::size_t M>
  requires(M < N) FixedSum(const FixedSum<T, M>& fewer) : size_(fewer.size()) {
    for (std::size_t i = 0; i < size_; ++i) terms_[i] = fewer[i];
  }

  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  const T& operator[](std::size_t i) const { return terms_[i]; }
  T& operator[](std::size_t i) { return terms_[i]; }
  const T* begin() const { return terms_.data(); }
  const T* end() const { return terms_.data() + size_; }
  T* begin() { return terms_.data(); }
  T* end() { return terms_.data() + size_; }
  operator std::span<const T>() const { return {begin(), end()}; }

  // This sum's terms followed by more's.
  template <std::size_t M>
  [[nodiscard]] FixedSum<T, N + M> concat(const FixedSum<T, M>& more) const {
    FixedSum<T, N + M> sum = *this;
    for (const T& t : more) sum.push(t);
    return sum;
  }
  // f applied to each term.
  template <class F>
  [[nodiscard]] auto map(F f) const {
    FixedSum<decltype(f(terms_[0])), N> out;
    for (const T& t : *this) out.push(f(t));
    return out;
  }

 private:
  template <class, std::size_t>
  friend class FixedSum;
  void push(T t) { terms_[size_++] = t; }  // only where the capacity is known to suffice

  std::array<T, N> terms_{};
  std::size_t size_ = 0;
};

// The exact real value sum x * y over the products (finite factors).
template <std::size_t N>
using ProductSum = FixedSum<Product, N>;
// The exact real value sum of the doubles, e.g. J_min = Jhat - rJ as {Jhat, -rJ}.
template <std::size_t N>
using DoubleSum = FixedSum<double, N>;

// Every term of the sum is exactly evaluable (above).
inline bool within_window(std::span<const Product> sum) {
  for (const auto [x, y] : sum) {
    if (!within_window(x, y, x * y)) return false;
  }
  return true;
}

// The most products one evaluated sum may hold, so an expansion holds at most
// twice as many components.
inline constexpr std::size_t kMaxProducts = 8;

// The evaluations on spans, for at most kMaxProducts products in all (the
// templates below check that at compile time; more give nullopt).
std::optional<int> sign_of(std::span<const Product> sum);
std::optional<double> floor_of_quotient(std::span<const Product> n, std::span<const double> d);
std::optional<double> ceil_of_quotient(std::span<const Product> n, std::span<const double> d);

// The components of the exact sum as a compressed nonoverlapping expansion,
// smallest first (none for zero): doubles whose exact sum is that of the
// products, the largest within an ulp of it. nullopt outside the window.
std::optional<DoubleSum<2 * kMaxProducts>> components_of(std::span<const Product> sum);

// -1, 0 or +1; nullopt when the terms span too wide a range of magnitudes.
template <std::size_t N>
std::optional<int> sign(const ProductSum<N>& sum) {
  static_assert(N <= kMaxProducts);
  return exact::sign_of(sum);
}

// The largest double <= n/d, or the smallest double >= n/d, for an exactly
// positive d; an exact zero gives +0. nullopt as for sign(). The remainder
// n - q d holds both sums' terms.
template <std::size_t N, std::size_t M>
std::optional<double> floor_quotient(const ProductSum<N>& n, const DoubleSum<M>& d) {
  static_assert(N + M <= kMaxProducts);
  return exact::floor_of_quotient(n, d);
}
template <std::size_t N, std::size_t M>
std::optional<double> ceil_quotient(const ProductSum<N>& n, const DoubleSum<M>& d) {
  static_assert(N + M <= kMaxProducts);
  return exact::ceil_of_quotient(n, d);
}

}  // namespace accel::exact
