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

// value = 2^-scale * sum(terms): a nonoverlapping expansion, smallest first.
// Grow-expansion adds at most one component a term, two terms a product.
struct Expansion {
  std::array<double, 2 * kMaxProducts> terms;
  std::size_t size = 0;
  int scale = 0;

  [[nodiscard]] bool empty() const { return size == 0; }
  [[nodiscard]] double largest() const { return terms[size - 1]; }
};

// Shewchuk's GROW-EXPANSION with zero elimination: adds b exactly.
void grow(Expansion& e, double b) {
  std::size_t kept = 0;
  double sum = b;
  for (std::size_t i = 0; i < e.size; ++i) {
    const auto [s, error] = two_sum(sum, e.terms[i]);
    sum = s;
    if (error != 0) e.terms[kept++] = error;
  }
  e.size = kept;
  if (sum != 0) e.terms[e.size++] = sum;
}

// Shewchuk's COMPRESS: the same value, with the largest component now within
// one ulp of the whole sum (the quotient guess relies on that for speed only).
void compress(Expansion& e) {
  if (e.empty()) return;
  std::array<double, 2 * kMaxProducts> large;  // largest first
  std::size_t count = 0;
  double sum = e.terms[e.size - 1];
  for (std::size_t i = e.size - 1; i-- > 0;) {
    const auto [s, error] = two_sum(sum, e.terms[i]);
    if (error != 0) {
      large[count++] = s;
      sum = error;
    } else {
      sum = s;
    }
  }
  large[count++] = sum;
  e.size = 0;
  sum = large[count - 1];
  for (std::size_t i = count - 1; i-- > 0;) {
    const auto [s, error] = two_sum(large[i], sum);
    if (error != 0) e.terms[e.size++] = error;
    sum = s;
  }
  e.terms[e.size++] = sum;
}

std::optional<Expansion> evaluate(std::span<const Product> sum) {
  if (sum.size() > kMaxProducts) return std::nullopt;  // beyond the arrays
  Expansion out;
  // Inside the window TwoProduct on the factors themselves is exact, with no
  // scaling (expansion.hpp).
  if (within_window(sum)) {
    for (const auto [x, y] : sum) {
      if (x == 0 || y == 0) continue;
      const auto [hi, lo] = two_product(x, y);
      grow(out, hi);
      if (lo != 0) grow(out, lo);
    }
    compress(out);
    return out;
  }

  struct Part {
    TwoTerms mantissa_product;
    int exponent;
  };
  std::array<Part, kMaxProducts> parts;
  std::size_t count = 0;
  int top = INT_MIN;
  for (const auto [x, y] : sum) {
    if (x == 0 || y == 0) continue;
    int ex = 0;
    int ey = 0;
    const double mx = std::frexp(x, &ex);
    const double my = std::frexp(y, &ey);
    parts[count++] = {two_product(mx, my), ex + ey};
    top = std::max(top, ex + ey);
  }
  if (count == 0) return out;
  out.scale = kTop - top;
  for (std::size_t i = 0; i < count; ++i) {
    const Part& part = parts[i];
    const int shift = part.exponent + out.scale;
    for (const double term : {part.mantissa_product.hi, part.mantissa_product.lo}) {
      if (term == 0) continue;
      const double scaled = std::ldexp(term, shift);
      // Scaling up is exact; scaling down is exact iff it survives the trip back.
      if (std::ldexp(scaled, -shift) != term) return std::nullopt;
      grow(out, scaled);
    }
  }
  compress(out);
  return out;
}

int sign_of(const Expansion& e) {
  if (e.empty()) return 0;
  return e.largest() > 0 ? 1 : -1;
}

// A first guess for n/d from the leading components, within a few ulps.
double guess_quotient(const Expansion& n, const Expansion& d) {
  if (n.empty()) return 0;
  int en = 0;
  int ed = 0;
  const double fn = std::frexp(n.largest(), &en);
  const double fd = std::frexp(d.largest(), &ed);
  return std::clamp(std::ldexp(fn / fd, (en - n.scale) - (ed - d.scale)), -kMax, kMax);
}

double next_up(double x) { return std::nextafter(x, kInf); }
double next_down(double x) { return std::nextafter(x, -kInf); }

}  // namespace

std::optional<DoubleSum<2 * kMaxProducts>> components_of(std::span<const Product> sum) {
  if (!within_window(sum)) return std::nullopt;
  const auto e = evaluate(sum);  // inside the window only too many terms fail
  if (!e) return std::nullopt;
  return DoubleSum<2 * kMaxProducts>(e->terms, e->size);
}

std::optional<int> sign_of(std::span<const Product> sum) {
  const auto e = evaluate(sum);
  if (!e) return std::nullopt;
  return sign_of(*e);
}

std::optional<double> floor_of_quotient(std::span<const Product> n, std::span<const double> d) {
  if (n.size() + d.size() > kMaxProducts) return std::nullopt;  // beyond the arrays
  const auto numerator = evaluate(n);
  std::array<Product, kMaxProducts> products;
  std::size_t count = 0;
  for (const double term : d) products[count++] = {term, 1};
  const auto denominator = evaluate({products.data(), count});
  if (!numerator || !denominator) return std::nullopt;
  if (numerator->empty()) return 0.0;

  // sign(n - q d): since d > 0, >= 0 exactly when q <= n/d.
  std::copy(n.begin(), n.end(), products.begin());
  count = n.size();
  const auto remainder_sign = [&](double q) {
    std::size_t size = count;
    for (const double term : d) products[size++] = {-q, term};
    return sign_of(std::span<const Product>{products.data(), size});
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

std::optional<double> ceil_of_quotient(std::span<const Product> n, std::span<const double> d) {
  if (n.size() > kMaxProducts) return std::nullopt;  // beyond the array
  std::array<Product, kMaxProducts> negated;
  std::size_t count = 0;
  for (const auto [x, y] : n) negated[count++] = {-x, y};
  const auto q = floor_of_quotient({negated.data(), count}, d);
  if (!q) return std::nullopt;
  return 0.0 - *q;
}

}  // namespace accel::exact
