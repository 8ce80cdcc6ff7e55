// Beyond the box (beyond_box.hpp) against the exact rational reference
// (beyond_box_reference.hpp): the shared fixture, today's cases bit for bit
// with the new keys at their defaults, certified ends the tightest doubles
// over random boxes of every sign case, dense samples of models inside the
// pieces and approaching every end, and every bad input.
#include "accel/beyond_box.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "accel/certified.hpp"
#include "beyond_box_reference.hpp"
#include "exact_reference.hpp"
#include "fixtures.hpp"

namespace accel {
namespace {

using nlohmann::json;
using testing::six_decimals;
namespace ref = reference;

const json& fixture() { return testing::beyond_box_fixture(); }
BeyondBoxParameters parameters_from(const json& params) {
  return testing::beyond_box_parameters_from(params);
}

BeyondBoxBounds plain(const BeyondBoxParameters& p) {
  const auto b = beyond_box_bounds(p);
  EXPECT_TRUE(b.ok()) << b.error();
  return b.value();
}

CertifiedBeyondBoxBounds certified(const BeyondBoxParameters& p) {
  const auto b = certified_beyond_box_bounds(IntervalBeyondBoxParameters::points(p));
  EXPECT_TRUE(b.ok()) << b.error();
  return b.value();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Empty when the certified pieces are the exact ones, each end the tightest double.
std::string certified_violation(const CertifiedBeyondBoxBounds& b, const ref::ExactBeyondBox& e) {
  if (b.pieces.size() != e.pieces.size()) {
    return std::to_string(b.pieces.size()) + " pieces, exactly " + std::to_string(e.pieces.size());
  }
  for (std::size_t i = 0; i < b.pieces.size(); ++i) {
    if (!ref::is_floor(b.pieces[i].lo, e.pieces[i].lo)) return "piece " + std::to_string(i) + " lo";
    if (!ref::is_ceil(b.pieces[i].hi, e.pieces[i].hi)) return "piece " + std::to_string(i) + " hi";
  }
  if (e.worst_error && !ref::is_ceil(*b.worst_error, *e.worst_error)) return "worst error";
  if (!ref::is_floor(b.torque.lo, e.torque) || !ref::is_ceil(b.torque.hi, e.torque))
    return "torque";
  if (e.torque_range.has_value() != b.torque_range.has_value()) return "torque range given";
  if (e.torque_range && (!ref::is_floor(b.torque_range->lo, e.torque_range->lo) ||
                         !ref::is_ceil(b.torque_range->hi, e.torque_range->hi))) {
    return "torque range";
  }
  return "";
}

TEST(BeyondBox, FixtureCasesInEveryForm) {
  for (const json& c : fixture().at("cases")) {
    SCOPED_TRACE(c.at("name").get<std::string>());
    const BeyondBoxParameters p = parameters_from(c.at("params"));
    const json& expect = c.at("expect");
    const BeyondBoxBounds b = plain(p);
    ASSERT_EQ(b.pieces.size(), expect.at("pieces").size());
    for (std::size_t i = 0; i < b.pieces.size(); ++i) {
      EXPECT_EQ(six_decimals(b.pieces[i].lo), expect.at("pieces")[i][0]);
      EXPECT_EQ(six_decimals(b.pieces[i].hi), expect.at("pieces")[i][1]);
    }
    EXPECT_EQ(six_decimals(b.acceleration.lo), expect.at("acceleration")[0]);
    EXPECT_EQ(six_decimals(b.acceleration.hi), expect.at("acceleration")[1]);
    EXPECT_EQ(six_decimals(b.torque), expect.at("torque"));
    EXPECT_EQ(b.worst_error.has_value(), expect.contains("worstError"));
    if (b.worst_error) {
      EXPECT_EQ(six_decimals(*b.worst_error), expect.at("worstError"));
    }
    EXPECT_EQ(b.torque_range.has_value(), expect.contains("torqueRange"));
    if (b.torque_range) {
      EXPECT_EQ(six_decimals(b.torque_range->lo), expect.at("torqueRange")[0]);
      EXPECT_EQ(six_decimals(b.torque_range->hi), expect.at("torqueRange")[1]);
    }
    EXPECT_EQ(certified_violation(certified(p), ref::exact_beyond_box(p)), "");
    if (c.contains("gap")) {
      // The hull claims the gap's value; no model in the box gives it.
      const double gap = std::stod(c.at("gap").get<std::string>());
      EXPECT_TRUE(b.acceleration.lo < gap && gap < b.acceleration.hi);
      for (const Interval& piece : b.pieces) EXPECT_FALSE(piece.lo <= gap && gap <= piece.hi);
    }
  }
}

TEST(BeyondBox, DefaultsGiveTodaysBoundBitForBit) {
  const json& seed = testing::seed_fixture();
  int checked = 0;
  for (const json& c : seed.at("cases")) {
    ParameterSet today = testing::parameters_from(c.at("params"));
    const auto reference = resolve_case(today);
    if (!reference.ok()) continue;
    const auto bounds = acceleration_bounds(reference.value().family, reference.value().command);
    const auto cert = certified_bounds(IntervalParameterSet::points(today));
    if (!bounds.ok() || !cert.ok()) continue;
    BeyondBoxParameters p;
    static_cast<ParameterSet&>(p) = today;
    p.fc_min = 0;
    p.fc_max = 0;
    p.fc_hat = 0;
    p.v_err = 0;
    const BeyondBoxBounds b = plain(p);
    ASSERT_EQ(b.pieces.size(), 1U);
    EXPECT_TRUE(same_bits(b.acceleration.lo, bounds.value().acceleration.lo));
    EXPECT_TRUE(same_bits(b.acceleration.hi, bounds.value().acceleration.hi));
    EXPECT_TRUE(same_bits(b.pieces[0].lo, bounds.value().acceleration.lo));
    EXPECT_TRUE(same_bits(b.torque, bounds.value().torque));
    EXPECT_EQ(b.worst_error.has_value(), bounds.value().worst_error.has_value());
    if (b.worst_error) {
      EXPECT_TRUE(same_bits(*b.worst_error, *bounds.value().worst_error));
    }
    const CertifiedBeyondBoxBounds cb = certified(p);
    EXPECT_TRUE(same_bits(cb.acceleration.lo, cert.value().acceleration.lo));
    EXPECT_TRUE(same_bits(cb.acceleration.hi, cert.value().acceleration.hi));
    EXPECT_EQ(cb.tightest, cert.value().tightest);
    ++checked;
  }
  EXPECT_GE(checked, 5);
  // The fixture's own "sameAs" cases name the seed case they reproduce.
  for (const json& c : fixture().at("cases")) {
    if (!c.contains("sameAs")) continue;
    for (const json& s : seed.at("cases")) {
      if (s.at("name") != c.at("sameAs")) continue;
      const auto today = resolve_case(testing::parameters_from(s.at("params")));
      const auto bounds = acceleration_bounds(today.value().family, today.value().command);
      const BeyondBoxBounds b = plain(parameters_from(c.at("params")));
      EXPECT_TRUE(same_bits(b.acceleration.lo, bounds.value().acceleration.lo));
      EXPECT_TRUE(same_bits(b.acceleration.hi, bounds.value().acceleration.hi));
    }
  }
}

// Random boxes over every sign case: the speeds near zero against E, both
// framings, friction, compensation, every range form, a torque or a request.
class Boxes {
 public:
  explicit Boxes(unsigned seed) : rng_(seed) {}
  BeyondBoxParameters next() {
    BeyondBoxParameters p;
    p.j_hat = uniform(0.5, 2);
    p.b_hat = uniform(0, 0.5);
    switch (pick(3)) {
      case 0:
        p.r_j = uniform(0, 0.4) * *p.j_hat;
        break;
      case 1:
        p.pct_j = uniform(0, 40);
        break;
      default:
        p.j_min = *p.j_hat * uniform(0.6, 1);
        p.j_max = *p.j_hat * uniform(1, 1.4);
    }
    switch (pick(3)) {
      case 0:
        p.r_b = uniform(0, 1) * *p.b_hat;
        break;
      case 1:
        p.pct_b = uniform(0, 100);
        break;
      default:
        p.b_min = *p.b_hat * uniform(0, 1);
        p.b_max = *p.b_hat + uniform(0, 0.3);
    }
    if (pick(2) == 0) {
      p.d_max = uniform(0, 0.3);
    } else {
      p.d_min = uniform(-0.3, 0.1);
      p.d_max = *p.d_min + uniform(0, 0.4);
    }
    const double e = pick(4) == 0 ? 0 : uniform(0, 0.3);
    if (e > 0 || pick(2) == 0) p.v_err = e;
    const double speed = pick(5) == 0 ? 0 : uniform(-1.5, 1.5) * (pick(2) == 0 ? e : 1);
    (pick(2) == 0 ? p.velocity : p.v_measured) = speed;
    if (pick(3) != 0) {
      p.fc_min = uniform(0, 0.3);
      p.fc_max = *p.fc_min + uniform(0, 0.3);
    }
    if (pick(2) == 0) p.fc_hat = uniform(0, 0.5);
    (pick(4) == 0 ? p.torque : p.a_des) = uniform(-1, 1);
    return p;
  }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

 private:
  std::mt19937_64 rng_;
};

TEST(BeyondBox, CertifiedEndsAreTheTightestOverRandomBoxes) {
  Boxes boxes(20261225);
  int disconnected = 0;
  for (int i = 0; i < 3000; ++i) {
    const BeyondBoxParameters p = boxes.next();
    const auto b = certified_beyond_box_bounds(IntervalBeyondBoxParameters::points(p));
    ASSERT_TRUE(b.ok()) << b.error();
    const ref::ExactBeyondBox e = ref::exact_beyond_box(p);
    ASSERT_EQ(certified_violation(b.value(), e), "") << "box " << i;
    EXPECT_TRUE(b.value().tightest);
    disconnected += e.pieces.size() > 1;
    // The plain ends are the exact ones to within rounding, piece for piece
    // (unless two pieces nearly touch, where a rounded comparison may merge).
    const BeyondBoxBounds plain_b = plain(p);
    if (plain_b.pieces.size() != e.pieces.size()) continue;
    for (std::size_t k = 0; k < e.pieces.size(); ++k) {
      EXPECT_NEAR(plain_b.pieces[k].lo, e.pieces[k].lo.get_d(), 1e-12);
      EXPECT_NEAR(plain_b.pieces[k].hi, e.pieces[k].hi.get_d(), 1e-12);
    }
  }
  EXPECT_GT(disconnected, 100);
}

// A model drawn from the box (each coordinate at an end or anywhere between),
// its acceleration exactly: always inside a certified piece; and over many
// draws every piece end is approached.
TEST(BeyondBox, SampledModelsStayInsideThePiecesAndApproachEveryEnd) {
  Boxes boxes(7);
  for (int i = 0; i < 60; ++i) {
    const BeyondBoxParameters p = boxes.next();
    const CertifiedBeyondBoxBounds b = certified(p);
    const ref::ExactModel m = ref::exact_model(p);
    std::vector<double> nearest(2 * b.pieces.size(), std::numeric_limits<double>::infinity());
    const auto between = [&](const mpq_class& lo, const mpq_class& hi) -> mpq_class {
      // At an end nine draws in ten, so that every corner of the six
      // coordinates is drawn many times.
      const int k = boxes.pick(20);
      if (k < 9) return lo;
      if (k < 18) return hi;
      return lo + (hi - lo) * mpq_class(boxes.uniform(0, 1));
    };
    // A speed in [lo, hi] with sign s: a limit end 0 of a moving part is
    // approached from its side.
    const auto speed_in = [&](const ref::SpeedPart& part) -> mpq_class {
      mpq_class x = between(part.lo, part.hi);
      if (part.sign != 0 && x == 0) x = mpq_class(part.sign * 1e-12);
      return x;
    };
    for (int s = 0; s < 4000; ++s) {
      const auto v_parts = ref::true_parts(m);
      const auto c_parts = ref::command_parts(m);
      const ref::SpeedPart& v = v_parts[boxes.pick(static_cast<int>(v_parts.size()))];
      const ref::SpeedPart& c = c_parts[boxes.pick(static_cast<int>(c_parts.size()))];
      const mpq_class tau = ref::command(m, speed_in(c), c.sign);
      const mpq_class a = ref::acceleration(between(m.j_lo, m.j_hi), between(m.b_lo, m.b_hi),
                                            between(m.d_lo, m.d_hi), between(m.f_lo, m.f_hi),
                                            speed_in(v), v.sign, tau);
      bool inside = false;
      for (std::size_t k = 0; k < b.pieces.size(); ++k) {
        inside = inside || (mpq_class(b.pieces[k].lo) <= a && a <= mpq_class(b.pieces[k].hi));
        nearest[2 * k] = std::min(nearest[2 * k], std::fabs(a.get_d() - b.pieces[k].lo));
        nearest[2 * k + 1] = std::min(nearest[2 * k + 1], std::fabs(a.get_d() - b.pieces[k].hi));
      }
      ASSERT_TRUE(inside) << "box " << i << " sample " << s << " a = " << a.get_d();
    }
    for (const double d : nearest) EXPECT_LT(d, 1e-9) << "box " << i;
  }
}

TEST(BeyondBox, EveryBadInputNamesItsParameterAndRule) {
  for (const json& c : fixture().at("errors")) {
    const BeyondBoxParameters p = parameters_from(c.at("params"));
    for (const bool cert : {false, true}) {
      const InputError error =
          cert ? certified_beyond_box_bounds(IntervalBeyondBoxParameters::points(p)).input_error()
               : beyond_box_bounds(p).input_error();
      EXPECT_EQ(error.text(), c.at("message"));
      EXPECT_EQ(error.text(Symbols::lesson), c.at("lessonMessage"));
      EXPECT_EQ(error.keys, c.at("keys").get<std::vector<std::string>>());
    }
  }
  // A non-number in each key, named by its symbol.
  const BeyondBoxParameters base = parameters_from(fixture().at("cases")[0].at("params"));
  for (const char* key : {"fcMin", "fcMax", "fcHat", "vErr", "vMeasured", "jHat", "aDes"}) {
    BeyondBoxParameters p = base;
    p.*beyond_box_name(key)->field = std::nan("");
    const auto b = beyond_box_bounds(p);
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.error().find("must be a number"), std::string::npos) << b.error();
    EXPECT_EQ(b.input_error().keys, std::vector<std::string>{key});
  }
  BeyondBoxParameters p = base;
  p.fc_hat = std::numeric_limits<double>::infinity();
  EXPECT_EQ(beyond_box_bounds(p).error(),
            "Fhat is beyond the largest number this lab can hold (about 1.8e308)");
}

TEST(BeyondBox, SweepHoldsEachPointsPiecesCompactly) {
  BeyondBoxParameters p = parameters_from(fixture().at("cases")[0].at("params"));
  p.a_des.reset();
  const auto band = beyond_box_sweep(p, {-1, 1, 21});
  ASSERT_TRUE(band.ok()) << band.error();
  const BeyondBoxBand& s = band.value();
  ASSERT_EQ(s.piece_offsets.size(), s.a_des.size() + 1);
  EXPECT_EQ(s.piece_ends.size(), 2 * s.piece_offsets.back());
  for (std::size_t i = 0; i < s.a_des.size(); ++i) {
    BeyondBoxParameters at = p;
    at.a_des = s.a_des[i];
    const BeyondBoxBounds b = plain(at);
    ASSERT_EQ(s.piece_offsets[i + 1] - s.piece_offsets[i], b.pieces.size());
    for (std::size_t k = 0; k < b.pieces.size(); ++k) {
      EXPECT_TRUE(same_bits(s.piece_ends[2 * (s.piece_offsets[i] + k)], b.pieces[k].lo));
      EXPECT_TRUE(same_bits(s.piece_ends[2 * (s.piece_offsets[i] + k) + 1], b.pieces[k].hi));
    }
    EXPECT_TRUE(same_bits(s.a_min[i], b.acceleration.lo));
    EXPECT_TRUE(same_bits(s.a_max[i], b.acceleration.hi));
  }
  const auto cert = certified_beyond_box_sweep(IntervalBeyondBoxParameters::points(p), {-1, 1, 21});
  ASSERT_TRUE(cert.ok()) << cert.error();
  EXPECT_EQ(cert.value().piece_offsets, s.piece_offsets);
}

}  // namespace
}  // namespace accel
