#include "decimal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "accel/number_text.hpp"

namespace accel::decimal {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Beyond this, a decimal exponent only tells "far outside the double range".
constexpr long long kExponentLimit = 1'000'000'000'000;
// A double's exact decimal has at most 767 significant digits, the midpoint
// of two neighbours at most 768; digits beyond these never decide a
// comparison with either (decimal.hpp).
constexpr std::size_t kKeptDigits = 800;
// How far below the larger term a sum keeps the smaller one exactly.
constexpr long long kSumReach = 1200;
// 10^309 > DBL_MAX and 10^-324 < 2^-1074: the exponent alone decides there.
constexpr long long kAboveDoubles = 309;
constexpr long long kBelowDoubles = -324;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

void strip_zeros(Decimal& d) {
  const auto first = d.digits.find_first_not_of('0');
  if (first == std::string::npos) {
    d.digits.clear();
    d.exponent = 0;
    return;
  }
  const auto last = d.digits.find_last_not_of('0');
  d.exponent += static_cast<long long>(d.digits.size() - 1 - last);
  d.digits = d.digits.substr(first, last + 1 - first);
}

// The same comparisons with doubles (and their midpoints) in at most
// kKeptDigits digits: the dropped tail, never zero, becomes one last 1.
Decimal capped(Decimal d) {
  if (d.digits.size() <= kKeptDigits) return d;
  const auto dropped = static_cast<long long>(d.digits.size() - kKeptDigits);
  d.digits.resize(kKeptDigits - 1);
  d.digits += '1';
  d.exponent += dropped;
  strip_zeros(d);
  return d;
}

// A nonnegative integer in little-endian base-10^9 limbs, for exact().
using DecimalLimbs = std::vector<std::uint64_t>;
constexpr std::uint64_t kDecimalLimb = 1'000'000'000;

// factor <= 2^32, so limb * factor + carry stays below 2^64.
void multiply(DecimalLimbs& n, std::uint64_t factor) {
  std::uint64_t carry = 0;
  for (auto& limb : n) {
    const std::uint64_t v = limb * factor + carry;
    limb = v % kDecimalLimb;
    carry = v / kDecimalLimb;
  }
  for (; carry != 0; carry /= kDecimalLimb) n.push_back(carry % kDecimalLimb);
}

void multiply_power(DecimalLimbs& n, std::uint64_t base, int power) {
  std::uint64_t batch = 1;
  int batch_power = 0;
  while (batch * base <= (std::uint64_t{1} << 32)) {
    batch *= base;
    ++batch_power;
  }
  for (; power >= batch_power; power -= batch_power) multiply(n, batch);
  for (; power > 0; --power) multiply(n, base);
}

// A nonnegative integer in little-endian base-2^32 limbs, for comparing a
// decimal with doubles in binary.
class Binary {
 public:
  explicit Binary(std::uint64_t value = 0) {
    for (; value != 0; value >>= 32) limbs_.push_back(static_cast<std::uint32_t>(value));
  }
  static Binary of_digits(std::string_view digits) {
    Binary n;
    for (std::size_t i = 0; i < digits.size(); i += 9) {
      const auto chunk = digits.substr(i, 9);
      std::uint32_t scale = 1;
      std::uint32_t value = 0;
      for (const char c : chunk) {
        scale *= 10;
        value = value * 10 + static_cast<std::uint32_t>(c - '0');
      }
      n.multiply_add(scale, value);
    }
    return n;
  }

  // *this = *this * factor + addend.
  void multiply_add(std::uint32_t factor, std::uint32_t addend = 0) {
    std::uint64_t carry = addend;
    for (auto& limb : limbs_) {
      const std::uint64_t v = std::uint64_t{limb} * factor + carry;
      limb = static_cast<std::uint32_t>(v);
      carry = v >> 32;
    }
    if (carry != 0) limbs_.push_back(static_cast<std::uint32_t>(carry));
    while (!limbs_.empty() && limbs_.back() == 0) limbs_.pop_back();
  }
  void multiply_power_of_five(long long power) {
    constexpr std::uint32_t kFive13 = 1'220'703'125;  // 5^13 < 2^32
    for (; power >= 13; power -= 13) multiply_add(kFive13);
    for (; power > 0; --power) multiply_add(5);
  }
  [[nodiscard]] Binary times(std::uint64_t factor) const {
    Binary low = *this;
    low.multiply_add(static_cast<std::uint32_t>(factor));
    Binary high = *this;
    high.multiply_add(static_cast<std::uint32_t>(factor >> 32));
    high.shift_left(32);
    low.add(high);
    return low;
  }
  void shift_left(long long bits) {
    if (limbs_.empty() || bits == 0) return;
    const auto whole = static_cast<std::size_t>(bits / 32);
    const int part = static_cast<int>(bits % 32);
    limbs_.insert(limbs_.begin(), whole, 0);
    if (part == 0) return;
    std::uint32_t carry = 0;
    for (std::size_t i = whole; i < limbs_.size(); ++i) {
      const std::uint32_t limb = limbs_[i];
      limbs_[i] = (limb << part) | carry;
      carry = limb >> (32 - part);
    }
    if (carry != 0) limbs_.push_back(carry);
  }
  void add(const Binary& other) {
    if (limbs_.size() < other.limbs_.size()) limbs_.resize(other.limbs_.size(), 0);
    std::uint64_t carry = 0;
    for (std::size_t i = 0; i < limbs_.size(); ++i) {
      const std::uint64_t v =
          std::uint64_t{limbs_[i]} + (i < other.limbs_.size() ? other.limbs_[i] : 0) + carry;
      limbs_[i] = static_cast<std::uint32_t>(v);
      carry = v >> 32;
    }
    if (carry != 0) limbs_.push_back(static_cast<std::uint32_t>(carry));
  }
  static int order(const Binary& a, const Binary& b) {
    if (a.limbs_.size() != b.limbs_.size()) return a.limbs_.size() < b.limbs_.size() ? -1 : 1;
    for (std::size_t i = a.limbs_.size(); i-- > 0;) {
      if (a.limbs_[i] != b.limbs_[i]) return a.limbs_[i] < b.limbs_[i] ? -1 : 1;
    }
    return 0;
  }

 private:
  std::vector<std::uint32_t> limbs_;  // no leading zero limbs
};

// m 2^e, the form of a double (or of the midpoint of two) in comparisons.
struct Dyadic {
  std::uint64_t m;
  long long e;
};

// A finite double >= 0 as m 2^e with m < 2^53.
Dyadic dyadic(double x) {
  if (x == 0) return {0, 0};
  int e = 0;
  const double f = std::frexp(x, &e);
  return {static_cast<std::uint64_t>(std::ldexp(f, 53)), e - 53};
}

// The midpoint of two neighbouring doubles 0 <= lo < hi (hi may be +inf).
Dyadic midpoint(double lo, double hi) {
  const Dyadic h = std::isinf(hi) ? Dyadic{std::uint64_t{1} << 52, 972} : dyadic(hi);
  const Dyadic l = lo == 0 ? Dyadic{0, h.e} : dyadic(lo);
  const long long s = std::min(l.e, h.e);
  // Neighbours' exponents differ by at most one, so the sum stays below 2^56.
  return {(l.m << (l.e - s)) + (h.m << (h.e - s)), s - 1};
}

// |x| = D 10^E, held as D 5^E 2^E (E >= 0) or D 2^E / 5^-E (E < 0), ready to
// be compared with any m 2^e: the power of five is made once.
class Magnitude {
 public:
  explicit Magnitude(const Decimal& x) : digits_(Binary::of_digits(x.digits)), two_(x.exponent) {
    if (x.exponent >= 0) {
      digits_.multiply_power_of_five(x.exponent);
    } else {
      five_.multiply_power_of_five(-x.exponent);
    }
  }
  // The sign of |x| - m 2^e.
  [[nodiscard]] int compare(Dyadic d) const {
    Binary left = digits_;
    Binary right = five_.times(d.m);
    const long long s = std::min(two_, d.e);
    left.shift_left(two_ - s);
    right.shift_left(d.e - s);
    return Binary::order(left, right);
  }
  [[nodiscard]] int compare(double x) const { return compare(dyadic(x)); }

 private:
  Binary digits_;
  Binary five_{1};
  long long two_;
};

// The order of |a| and |b|.
int compare_magnitudes(const Decimal& a, const Decimal& b) {
  if (a.zero() || b.zero()) return a.zero() == b.zero() ? 0 : (a.zero() ? -1 : 1);
  if (a.position() != b.position()) return a.position() < b.position() ? -1 : 1;
  // Without trailing zeros, a digit string that is a prefix of the other is smaller.
  const int c = a.digits.compare(b.digits);
  return (c > 0) - (c < 0);
}

// The magnitude's digits at 10^exponent, for digit-wise sums.
std::string aligned(const Decimal& x, long long exponent, std::size_t width) {
  std::string digits = x.digits + std::string(static_cast<std::size_t>(x.exponent - exponent), '0');
  return std::string(width - digits.size(), '0') + digits;
}

// x rounded half up to at most `keep` significant digits.
Decimal rounded(Decimal x, std::size_t keep) {
  if (x.digits.size() <= keep) return x;
  const bool up = x.digits[keep] >= '5';
  x.exponent += static_cast<long long>(x.digits.size() - keep);
  x.digits.resize(keep);
  if (up) {
    std::size_t i = keep;
    while (i-- > 0 && x.digits[i] == '9') x.digits[i] = '0';
    if (i == std::string::npos) {
      x.digits.insert(x.digits.begin(), '1');
    } else {
      ++x.digits[i];
    }
  }
  strip_zeros(x);
  return x;
}

std::string scientific(const Decimal& x) {
  std::string text = x.negative ? "-" : "";
  text += x.digits.substr(0, 1);
  if (x.digits.size() > 1) text.append(".").append(x.digits, 1);
  const long long exponent = x.position() - 1;
  std::string power = std::to_string(exponent < 0 ? -exponent : exponent);
  if (power.size() < 2) power.insert(0, 1, '0');
  return text.append(exponent < 0 ? "e-" : "e+").append(power);
}

}  // namespace

std::optional<Decimal> parse(std::string_view text) {
  Decimal d;
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) d.negative = text[i++] == '-';
  bool point = false;
  long long fraction_digits = 0;
  for (; i < text.size(); ++i) {
    if (is_digit(text[i])) {
      d.digits += text[i];
      if (point) ++fraction_digits;
    } else if (text[i] == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (d.digits.empty()) return std::nullopt;
  long long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool negative_exponent = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative_exponent = text[i++] == '-';
    if (i == text.size()) return std::nullopt;
    for (; i < text.size() && is_digit(text[i]); ++i) {
      exponent = std::min(exponent * 10 + (text[i] - '0'), kExponentLimit);
    }
    if (negative_exponent) exponent = -exponent;
  }
  if (i != text.size()) return std::nullopt;
  d.exponent = exponent - fraction_digits;
  strip_zeros(d);
  return d;
}

// Every double is m 2^e with an integer m, hence m 5^-e 10^e when e < 0.
Decimal exact(double x) {
  Decimal d;
  d.negative = std::signbit(x);
  if (x == 0) return d;
  int e = 0;
  std::uint64_t m = static_cast<std::uint64_t>(std::ldexp(std::frexp(std::fabs(x), &e), 53));
  e -= 53;
  for (; m % 2 == 0; m /= 2) ++e;
  DecimalLimbs n{m % kDecimalLimb, m / kDecimalLimb};
  if (e >= 0) {
    multiply_power(n, 2, e);
  } else {
    multiply_power(n, 5, -e);
    d.exponent = e;
  }
  while (n.back() == 0) n.pop_back();
  d.digits = std::to_string(n.back());
  for (std::size_t i = n.size() - 1; i-- > 0;) {
    const std::string limb = std::to_string(n[i]);
    d.digits += std::string(9 - limb.size(), '0') + limb;
  }
  strip_zeros(d);
  return d;
}

Decimal shortest(double x) { return *parse(shortest_text(x)); }

int compare(const Decimal& a, const Decimal& b) {
  const int sa = a.zero() ? 0 : (a.negative ? -1 : 1);
  const int sb = b.zero() ? 0 : (b.negative ? -1 : 1);
  if (sa != sb || sa == 0) return sa < sb ? -1 : (sa > sb ? 1 : 0);
  return sa * compare_magnitudes(a, b);
}

Decimal negated(Decimal x) {
  x.negative = !x.negative;
  return x;
}

Decimal sum(const Decimal& a, const Decimal& b) {
  if (a.zero()) return b;
  if (b.zero()) return a;
  const bool a_larger = compare_magnitudes(a, b) >= 0;
  const Decimal& large = a_larger ? a : b;
  Decimal small = a_larger ? b : a;
  // A term entirely below the larger one's last digit and far below its
  // first moves the sum off every number of fewer digits in the same
  // direction as a single digit there does.
  const long long floor = std::min(large.exponent, large.position() - kSumReach);
  if (small.position() <= floor) small = {small.negative, "1", floor - 1};
  const long long exponent = std::min(large.exponent, small.exponent);
  const auto width = static_cast<std::size_t>(large.position() - exponent) + 1;
  const std::string x = aligned(large, exponent, width);
  const std::string y = aligned(small, exponent, width);
  Decimal out{large.negative, std::string(width, '0'), exponent};
  const bool subtract = large.negative != small.negative;
  int carry = 0;
  for (std::size_t i = width; i-- > 0;) {
    int digit = (x[i] - '0') + (subtract ? -(y[i] - '0') : (y[i] - '0')) + carry;
    carry = digit < 0 ? -1 : (digit > 9 ? 1 : 0);
    digit -= 10 * carry;
    out.digits[i] = static_cast<char>('0' + digit);
  }
  strip_zeros(out);
  return out;
}

Decimal product(const Decimal& a, const Decimal& b) {
  if (a.zero() || b.zero()) return {};
  const Decimal x = capped(a);
  const Decimal y = capped(b);
  std::vector<std::uint32_t> columns(x.digits.size() + y.digits.size(), 0);
  for (std::size_t i = 0; i < x.digits.size(); ++i) {
    for (std::size_t j = 0; j < y.digits.size(); ++j) {
      columns[i + j + 1] += static_cast<std::uint32_t>((x.digits[i] - '0') * (y.digits[j] - '0'));
    }
  }
  Decimal out{x.negative != y.negative, std::string(columns.size(), '0'), x.exponent + y.exponent};
  std::uint32_t carry = 0;
  for (std::size_t i = columns.size(); i-- > 0;) {
    const std::uint32_t v = columns[i] + carry;
    out.digits[i] = static_cast<char>('0' + v % 10);
    carry = v / 10;
  }
  strip_zeros(out);
  return capped(out);
}

Interval enclosure(const Decimal& x) {
  const auto signed_interval = [&](double lo, double hi) {
    return x.negative ? Interval{-hi, -lo} : Interval{lo, hi};
  };
  if (x.zero()) return signed_interval(0, 0);
  if (x.position() > kAboveDoubles) return signed_interval(kMax, kInf);
  if (x.position() <= kBelowDoubles) return signed_interval(0, std::nextafter(0.0, 1.0));
  const Decimal magnitude = capped({false, x.digits, x.exponent});
  const Magnitude exact_magnitude(magnitude);
  // strtod of the leading digits lands within a few doubles of x; the exact
  // comparisons then step to the double just below or at it.
  const Decimal leading = rounded(magnitude, 17);
  const std::string guess_text = leading.digits + "e" + std::to_string(leading.exponent);
  double r = std::min(std::strtod(guess_text.c_str(), nullptr), kMax);
  while (r > 0 && exact_magnitude.compare(r) < 0) r = std::nextafter(r, 0.0);
  while (r < kMax && exact_magnitude.compare(std::nextafter(r, kInf)) >= 0) {
    r = std::nextafter(r, kInf);
  }
  if (exact_magnitude.compare(r) == 0) return signed_interval(r, r);
  return signed_interval(r, std::nextafter(r, kInf));
}

double nearest(const Decimal& x) {
  const Interval i = enclosure(x);
  if (i.lo == i.hi) return i.lo;
  const double lo = std::fabs(x.negative ? i.hi : i.lo);
  const double hi = std::fabs(x.negative ? i.lo : i.hi);
  int side = 0;
  if (x.position() > kAboveDoubles) {
    side = 1;
  } else if (x.position() <= kBelowDoubles) {
    side = -1;
  } else {
    side = Magnitude(capped({false, x.digits, x.exponent})).compare(midpoint(lo, hi));
  }
  // A tie goes to the even one (+inf counting as even above DBL_MAX).
  std::uint64_t lo_bits = 0;
  std::memcpy(&lo_bits, &lo, sizeof lo);  // std::bit_cast is missing from Emscripten 3.1.6's libc++
  const bool lo_even = (lo_bits & 1) == 0;
  const double magnitude = side < 0 || (side == 0 && lo_even) ? lo : hi;
  return x.negative ? -magnitude : magnitude;
}

std::string text(const Decimal& x) {
  if (x.zero()) return "0";
  const double n = nearest(x);
  if (std::isfinite(n) && std::fabs(n) >= std::numeric_limits<double>::min()) {
    return shortest_text(n);
  }
  return scientific(rounded(x, 17));
}

}  // namespace accel::decimal
