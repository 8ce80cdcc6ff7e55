#include "expansion.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

namespace accel::exact {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
// The largest term of an evaluated sum sits below 2^kTop, far enough below
// 2^1024 that no sum of a few dozen terms can overflow.
constexpr int kTop = 1000;

// a == hi + lo with hi and lo of at most 26 significant bits (Veltkamp).
TwoTerms split(double a) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  const double hi = c - (c - a);
  return {hi, a - hi};
}

// a * b == hi + lo exactly (Dekker). Called only on frexp mantissas, where
// |a|, |b| in [0.5, 1) rule out overflow and underflow in every step.
TwoTerms two_product(double a, double b) {
  const double p = a * b;
  const auto [a_hi, a_lo] = split(a);
  const auto [b_hi, b_lo] = split(b);
  return {p, ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo};
}

// value = 2^-scale * sum(terms): a nonoverlapping expansion, smallest first.
struct Expansion {
  std::vector<double> terms;
  int scale = 0;
};

// Shewchuk's GROW-EXPANSION with zero elimination: adds b exactly.
void grow(std::vector<double>& terms, double b) {
  std::size_t kept = 0;
  double sum = b;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const auto [s, error] = two_sum(sum, terms[i]);
    sum = s;
    if (error != 0) terms[kept++] = error;
  }
  terms.resize(kept);
  if (sum != 0) terms.push_back(sum);
}

// Shewchuk's COMPRESS: the same value, with the largest component now within
// one ulp of the whole sum (the quotient guess relies on that for speed only).
void compress(std::vector<double>& terms) {
  if (terms.empty()) return;
  std::vector<double> large;  // largest first
  double sum = terms.back();
  for (std::size_t i = terms.size() - 1; i-- > 0;) {
    const auto [s, error] = two_sum(sum, terms[i]);
    if (error != 0) {
      large.push_back(s);
      sum = error;
    } else {
      sum = s;
    }
  }
  large.push_back(sum);
  terms.clear();
  sum = large.back();
  for (std::size_t i = large.size() - 1; i-- > 0;) {
    const auto [s, error] = two_sum(large[i], sum);
    if (error != 0) terms.push_back(error);
    sum = s;
  }
  terms.push_back(sum);
}

std::optional<Expansion> evaluate(const ProductSum& sum) {
  struct Part {
    TwoTerms mantissa_product;
    int exponent;
  };
  std::vector<Part> parts;
  int top = INT_MIN;
  for (const auto [x, y] : sum) {
    if (x == 0 || y == 0) continue;
    int ex = 0;
    int ey = 0;
    const double mx = std::frexp(x, &ex);
    const double my = std::frexp(y, &ey);
    parts.push_back({two_product(mx, my), ex + ey});
    top = std::max(top, ex + ey);
  }
  Expansion out;
  if (parts.empty()) return out;
  out.scale = kTop - top;
  for (const Part& part : parts) {
    const int shift = part.exponent + out.scale;
    for (const double term : {part.mantissa_product.hi, part.mantissa_product.lo}) {
      if (term == 0) continue;
      const double scaled = std::ldexp(term, shift);
      // Scaling up is exact; scaling down is exact iff it survives the trip back.
      if (std::ldexp(scaled, -shift) != term) return std::nullopt;
      grow(out.terms, scaled);
    }
  }
  compress(out.terms);
  return out;
}

int sign_of(const Expansion& e) {
  if (e.terms.empty()) return 0;
  return e.terms.back() > 0 ? 1 : -1;
}

// A first guess for n/d from the leading components, within a few ulps.
double guess_quotient(const Expansion& n, const Expansion& d) {
  if (n.terms.empty()) return 0;
  int en = 0;
  int ed = 0;
  const double fn = std::frexp(n.terms.back(), &en);
  const double fd = std::frexp(d.terms.back(), &ed);
  return std::clamp(std::ldexp(fn / fd, (en - n.scale) - (ed - d.scale)), -kMax, kMax);
}

double next_up(double x) { return std::nextafter(x, kInf); }
double next_down(double x) { return std::nextafter(x, -kInf); }

}  // namespace

std::optional<int> sign(const ProductSum& sum) {
  const auto e = evaluate(sum);
  if (!e) return std::nullopt;
  return sign_of(*e);
}

std::optional<double> floor_quotient(const ProductSum& n, const DoubleSum& d) {
  const auto numerator = evaluate(n);
  ProductSum d_products;
  for (const double term : d) d_products.push_back({term, 1});
  const auto denominator = evaluate(d_products);
  if (!numerator || !denominator) return std::nullopt;
  if (numerator->terms.empty()) return 0.0;

  // sign(n - q d): since d > 0, >= 0 exactly when q <= n/d.
  ProductSum remainder = n;
  const std::size_t fixed = remainder.size();
  const auto remainder_sign = [&](double q) {
    remainder.resize(fixed);
    for (const double term : d) remainder.push_back({-q, term});
    return sign(remainder);
  };

  double q = guess_quotient(*numerator, *denominator);
  std::optional<int> s;
  while ((s = remainder_sign(q)) && *s < 0) {
    if (q == -kMax) return -kInf;  // n/d < -DBL_MAX
    q = next_down(q);
  }
  if (!s) return std::nullopt;
  // Now q <= n/d; climb while the next double still is. + 0.0 turns -0 into +0.
  while (*s > 0 && q != kMax) {
    s = remainder_sign(next_up(q));
    if (!s) return std::nullopt;
    if (*s < 0) break;
    q = next_up(q);
  }
  return q + 0.0;
}

std::optional<double> ceil_quotient(const ProductSum& n, const DoubleSum& d) {
  ProductSum negated = n;
  for (Product& p : negated) p.x = -p.x;
  const auto q = floor_quotient(negated, d);
  if (!q) return std::nullopt;
  return 0.0 - *q;
}

}  // namespace accel::exact
