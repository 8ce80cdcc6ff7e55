// Exact signs and directed quotients of short sums of products of doubles,
// computed with error-free transformations in round-to-nearest only, so the
// same code gives the same bits natively and in WebAssembly (which has no
// rounding modes). Build with -ffp-contract=off and never with fast-math:
// a fused or reordered operation breaks the exactness of the transformations.
//
// Method. A product sum S = sum x_i y_i (a plain summand z is z * 1) is
// evaluated exactly:
//   1. frexp splits each factor into a mantissa in [0.5, 1) and an exponent;
//      Dekker's TwoProduct with Veltkamp's split turns the product of the two
//      mantissas into hi + lo.
//   2. All terms are scaled by one power of two that puts the largest below
//      2^1000, with ldexp.
//   3. Shewchuk's grow-expansion adds the terms with TwoSum into an expansion,
//      and compress makes its largest component approximate the sum to within
//      one ulp.
// floor(n/d) for d > 0 is the double q with n - q d >= 0 > n - next_up(q) d.
// Both remainders are product sums, so their signs are exact. A guess from
// the leading components, within a few ulps, is stepped with nextafter until
// that holds; ceil(x) = -floor(-x).
//
// Proof sketch. (1) is exact: mantissa products lie in [0.25, 1) and are
// multiples of 2^-106, far from overflow and underflow, the conditions of
// Dekker's algorithm. (2) is exact for a term that is not pushed below
// 2^-1074; scaling up is always exact, so a round trip back detects every
// inexact scaling, and evaluation then reports failure instead. (3) is exact:
// TwoSum is error-free barring overflow (also with subnormals), and a few
// dozen terms below 2^1000 cannot overflow. Grow-expansion and compress keep
// the expansion nonoverlapping, so its largest component outweighs the rest
// and gives the sign. The stepping loops keep q <= n/d (resp. test the next
// double), terminate because q moves monotonically through finitely many
// doubles, and end at floor(n/d); at -DBL_MAX with n/d still below, the
// answer is -inf, and at DBL_MAX with n/d above, DBL_MAX: never an infinity
// on the wrong side. Every operation is an IEEE basic operation in round to
// nearest, frexp or nextafter (exact), or ldexp where its result is checked
// or only a guess, so the results are the same bits on every conforming
// platform, WebAssembly included.
//
// Range. Evaluation succeeds whenever the exponents of the nonzero products
// in one sum span at most 1968: with the largest scaled to below 2^1000, the
// last bit of the smallest (2^-106 below its leading bit) stays above 2^-1074.
// Products of doubles of magnitude in [2^-490, 2^490] always qualify; beyond,
// a failure is reported and the caller falls back.
#pragma once

#include <optional>
#include <vector>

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

// The exact real value sum x * y over the products (finite factors).
using ProductSum = std::vector<Product>;
// The exact real value sum of the doubles, e.g. J_min = Jhat - rJ as {Jhat, -rJ}.
using DoubleSum = std::vector<double>;

// -1, 0 or +1; nullopt when the terms span too wide a range of magnitudes.
std::optional<int> sign(const ProductSum& sum);

// The largest double <= n/d, or the smallest double >= n/d, for an exactly
// positive d; an exact zero gives +0. nullopt as for sign().
std::optional<double> floor_quotient(const ProductSum& n, const DoubleSum& d);
std::optional<double> ceil_quotient(const ProductSum& n, const DoubleSum& d);

}  // namespace accel::exact
