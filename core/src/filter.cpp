#include "filter.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace accel::filter {
namespace {

using exact::Product;

constexpr double kTiny = std::numeric_limits<double>::denorm_min();
constexpr double kNormal = std::numeric_limits<double>::min();
// The bounds of filter.hpp for up to kMaxTerms terms, as factors of A.
constexpr double kPlainBound = 0x1p-48;
constexpr double kCompensatedBound = 0x1p-96;
static_assert(kMaxTerms <= 16, "the bounds above are proven for at most 16 terms");

// The neighbours of a finite nonzero double, by its bits (nextafter is a
// library call, slow in WebAssembly): for x > 0 the next bit pattern is the
// next larger double, for x < 0 the next smaller. memcpy, as Emscripten
// 3.1.6's library has no std::bit_cast.
double with_bits_moved(double x, std::int64_t by) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof x);
  bits += static_cast<std::uint64_t>(by);
  std::memcpy(&x, &bits, sizeof x);
  return x;
}
double away_from_zero(double x) { return with_bits_moved(x, 1); }
double toward_zero(double x) { return with_bits_moved(x, -1); }
double next_up(double x) { return x > 0 ? away_from_zero(x) : toward_zero(x); }
double next_down(double x) { return x > 0 ? toward_zero(x) : away_from_zero(x); }

}  // namespace

std::optional<int> Cascade::sign() const {
  if (empty()) return 0;
  const double v = value();
  if (std::fabs(v) > magnitude_ * kCompensatedBound + kTiny) return v > 0 ? 1 : -1;
  return std::nullopt;
}

bool Cascade::below(double limit) const {
  // |S| <= (1 + u) |res| + B/2 for the bound B of sign(); the factors
  // 1 +- 2^-40 absorb this test's own roundings.
  const double bound = magnitude_ * kCompensatedBound + kTiny;
  return std::fabs(value()) * (1 + 0x1p-40) + 2 * bound < limit * (1 - 0x1p-40);
}

std::optional<int> sign_of(std::span<const Product> sum) {
  double s = 0;
  double magnitude = 0;
  for (const auto [x, y] : sum) {
    if (x == 0 || y == 0) continue;
    const double h = x * y;
    if (!exact::within_window(x, y, h)) return std::nullopt;
    s += h;
    magnitude += std::fabs(h);
  }
  if (magnitude == 0) return 0;  // every term has a zero factor
  if (std::fabs(s) > magnitude * kPlainBound) return s > 0 ? 1 : -1;

  Cascade compensated;
  for (const auto [x, y] : sum) {
    if (!compensated.add_inside(x, y)) return std::nullopt;  // inside, as checked above
  }
  return compensated.sign();
}

bool settle(Cascade& cascade, std::span<const Product> products) {
  if (cascade.empty() || std::fabs(cascade.value()) >= cascade.magnitude() * 0x1p-40) return true;
  const auto components = exact::components_of(products);
  if (!components) return false;
  cascade = Cascade{};
  for (const double c : *components) {
    if (!cascade.add_exact(c)) return false;
  }
  return true;
}

exact::ProductSum<2> Numerator::times(double factor, std::span<const double> d) {
  std::array<Product, 2> products{};
  for (std::size_t i = 0; i < d.size() && i < products.size(); ++i) products[i] = {-factor, d[i]};
  return {products, d.size()};
}

std::optional<int> Numerator::exact_remainder_sign(double q, std::span<const double> d,
                                                   double shift) const {
  return exact::sign(products_.concat(times(shift, d)).concat(times(q, d)));
}

std::optional<Interval> Numerator::quotient_of(std::span<const double> d, double shift) const {
  // The exact path evaluates d too, so its terms must be inside the window.
  double d_rounded = 0;
  for (const double term : d) {
    if (term != 0 && !exact::within_window(std::fabs(term))) return std::nullopt;
    d_rounded += term;
  }
  Cascade numerator = cascade_;
  if (shift != 0 &&
      (!exact::within_window(std::fabs(shift)) || !numerator.subtract_multiple(shift, d) ||
       !settle(numerator, products_.concat(times(shift, d))))) {
    return std::nullopt;
  }
  // Every term has a zero factor: n = 0, and the exact path answers +0 too.
  if (numerator.empty()) return Interval{0, 0};

  double q = numerator.value() / d_rounded;
  for (int round = 0; round < 2; ++round) {
    if (!exact::within_window(std::fabs(q))) return std::nullopt;
    // n - q d: its sign says on which side of q the exact n/d lies.
    Cascade remainder = numerator;
    if (!remainder.subtract_multiple(q, d)) return std::nullopt;
    auto side = remainder.sign();
    if (!side) side = exact_remainder_sign(q, d, shift);
    if (!side) return std::nullopt;
    if (*side == 0) return Interval{q, q};
    // n - q' d for the neighbour q' on that side: the extra terms
    // -(q' - q) d_k are a power of two times d_k, exact while normal.
    const double beyond = *side > 0 ? next_up(q) : next_down(q);
    const double step = beyond - q;
    // Mostly |n - q d| < |step| d is proven at once: n/d lies between q and
    // beyond. |step| fl(d) <= |step| d (1 + u) is exact while normal, and
    // below() allows for the u.
    const double step_d = std::fabs(step) * d_rounded;
    if (step_d >= 0x1p-1000 && remainder.below(step_d)) {
      return *side > 0 ? Interval{q, beyond} : Interval{beyond, q};
    }
    Cascade next = remainder;
    for (const double term : d) {
      const double t = -step * term;
      if ((t != 0 && !(std::fabs(t) >= kNormal)) || !next.add_exact(t)) return std::nullopt;
    }
    auto next_side = next.sign();
    if (!next_side) next_side = exact_remainder_sign(beyond, d, shift);
    if (!next_side) return std::nullopt;
    if (*next_side == 0) return Interval{beyond, beyond};
    if (*next_side != *side) return *side > 0 ? Interval{q, beyond} : Interval{beyond, q};
    // More than one ulp off: step by the remainder over d.
    q += remainder.value() / d_rounded;
  }
  return std::nullopt;
}

std::optional<double> Numerator::extreme_of(Extreme which, std::span<const double> d_small,
                                            std::span<const double> d_large) const {
  const auto n_sign = cascade_.sign();
  if (!n_sign) return std::nullopt;
  // The least floor is at the largest |n/d|'s end for n < 0, the smallest's
  // for n >= 0; the greatest ceiling the other way round.
  const bool small_end = (*n_sign < 0) == (which == Extreme::least);
  const std::span<const double> used = small_end ? d_small : d_large;
  const std::span<const double> other = small_end ? d_large : d_small;
  const auto q = quotient_of(used, 0);
  if (!q) return std::nullopt;
  const double answer = which == Extreme::least ? q->lo : q->hi;
  // n/other is within a few ulps of answer * fl(used) / fl(other), so the
  // exact path's remainder tests for it have products within a factor 2 of
  // these, and succeed while these lie inside the window halved.
  double used_rounded = 0;
  double other_rounded = 0;
  for (const double term : used) used_rounded += term;
  for (const double term : other) {
    if (term != 0 && !exact::within_window(std::fabs(term))) return std::nullopt;
    other_rounded += term;
  }
  if (answer == 0) return answer;  // n = 0: the exact path answers 0 without remainders
  const double q_other = answer * used_rounded / other_rounded;
  const auto inside = [](double m) {
    return exact::within_window(2 * m) && exact::within_window(m / 2);
  };
  if (!inside(std::fabs(q_other))) return std::nullopt;
  for (const double term : other) {
    if (term != 0 && !inside(std::fabs(q_other * term))) return std::nullopt;
  }
  return answer;
}

}  // namespace accel::filter
