// accel-bounds --certified as a user runs it: the report, --json and --batch
// lines, checked against an exact rational reference (GMP) through the binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "accel/certified.hpp"
#include "accel/decimal_text.hpp"
#include "accel/number_text.hpp"
#include "accel/parameters.hpp"
#include "answer_json.hpp"
#include "cli_run.hpp"
#include "exact_reference.hpp"
#include "fixtures.hpp"
#include "lesson_decimals.hpp"

namespace accel {
namespace {

namespace ref = reference;
using testing::CliRun;
using testing::interval_of;
using testing::lines_of;
using testing::number_of;
using testing::parse_answer;
using testing::run_cli;

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();

// A number in a --batch line: the double exactly, an infinity as 1e999.
std::string json_number(double x) {
  if (std::isinf(x)) return x > 0 ? "1e999" : "-1e999";
  return shortest_text(x);
}

TEST(CliCertified, ReportIsTheReadmeExampleByteForByte) {
  const CliRun run = run_cli("--certified --a-des -1");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out,
            "Certified bounds: each interval contains the exact value for the inputs, rounded "
            "outward to 6 decimals\n"
            "Model family: J in [0.799999, 1.200001] kg·m², B in [0.099999, 0.300001] N·m·s/rad, "
            "d in [-0.200001, 0.200001] N·m\n"
            "State: v in [1.000000, 1.000000] rad/s, a_des in [-1.000000, -1.000000] rad/s²\n"
            "Command: tau = Jhat a_des + Bhat v in [-0.800001, -0.799999] N·m\n"
            "Numerator range: N = tau - B v + d in [-1.300001, -0.699999] N·m\n"
            "Candidates N/J:\n"
            "  N_min/J_min in [-1.625001, -1.624999]  <- a_min\n"
            "  N_min/J_max in [-1.083334, -1.083333]\n"
            "  N_max/J_min in [-0.875001, -0.874999]\n"
            "  N_max/J_max in [-0.583334, -0.583333]  <- a_max\n"
            "Acceleration range: a in [-1.625001, -0.583333] rad/s²\n"
            "Worst absolute error: at most 0.625001 rad/s²\n"
            "Tightest doubles: yes, each end is the nearest double on its side of the exact "
            "value\n");
  EXPECT_TRUE(run.err.empty());
}

TEST(CliCertified, DefaultCaseRoundsTheLessonsRangeOutward) {
  const CliRun run = run_cli("--certified");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("\nAcceleration range: a in [0.583333, 1.625001] rad/s²\n"),
            std::string::npos)
      << run.out;
  // The same defaults and conflict rules as the plain mode: the explicit
  // ranges form and --torque drop the defaults they replace.
  const CliRun ranges = run_cli(
      "--certified --torque 1.2 --j-min 0.8 --j-max 1.2 --b-min 0.1 --b-max 0.3 --d-min -0.2 "
      "--d-max 0.2");
  ASSERT_EQ(ranges.status, 0) << ranges.err;
  const auto lines = lines_of(ranges.out);
  ASSERT_EQ(lines.size(), 12u) << ranges.out;
  EXPECT_EQ(lines[2], "State: v in [1.000000, 1.000000] rad/s");
  EXPECT_EQ(lines[3], "Applied torque: tau in [1.199999, 1.200001] N·m");
  EXPECT_EQ(lines[10], "Acceleration range: a in [0.583333, 1.625001] rad/s²");
  EXPECT_EQ(ranges.out.find("Worst absolute error"), std::string::npos);
}

TEST(CliCertified, ReportSaysWhenTheEndsAreNotTheTightest) {
  // N = Jhat a_des sums about 2^-1060 and 2^999 (certified_test's case): the
  // quotients fall back to interval arithmetic.
  const CliRun run = run_cli(
      "--certified --j-hat 9.3326361850321907e-302 --r-j 0 --b-hat 3.2733906078961419e150 "
      "--r-b 1.6366953039480709e150 --v 3.2733906078961419e150 --d-max 0 "
      "--a-des 8.6736173798840370e-19");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("\nTightest doubles: no, the ends still enclose the exact values but may "
                         "be an ulp or more wider than the nearest doubles\n"),
            std::string::npos)
      << run.out;
}

TEST(CliCertified, JsonHasEveryEndAsTheCoresDouble) {
  const CliRun run = run_cli("--certified --a-des -1 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(lines_of(run.out).size(), 1u);
  const auto json = parse_answer(run.out);
  const CertifiedBounds b = certified_bounds(test::lesson_decimals("-1")).value();
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"acceleration", "box", "candidates", "numerator",
                                            "tightest", "torque", "worstError"}));
  const auto same = [](const nlohmann::json& value, Interval expected) {
    const Interval got = interval_of(value);
    EXPECT_EQ(got.lo, expected.lo);
    EXPECT_EQ(got.hi, expected.hi);
  };
  same(json["torque"], b.torque);
  same(json["numerator"], b.numerator);
  same(json["acceleration"], b.acceleration);
  EXPECT_EQ(json["worstError"].get<double>(), *b.worst_error);
  EXPECT_EQ(json["tightest"], b.tightest);
  same(json["box"]["inertia"], b.box.inertia);
  same(json["box"]["damping"], b.box.damping);
  same(json["box"]["disturbance"], b.box.disturbance);
  EXPECT_EQ(json["box"].size(), 3u);
  ASSERT_EQ(json["candidates"].size(), 4u);
  const char* names[] = {"min", "max"};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& c = json["candidates"][k];
    EXPECT_EQ(c.size(), 5u);
    EXPECT_EQ(c["numerator"], names[k / 2]);
    EXPECT_EQ(c["inertia"], names[k % 2]);
    same(c["acceleration"], b.candidates[k].acceleration);
    EXPECT_EQ(c["attainsMin"], b.candidates[k].attains_min);
    EXPECT_EQ(c["attainsMax"], b.candidates[k].attains_max);
  }
  // The full doubles: a_max's upper end is 1.625 and one ulp, as the README says.
  EXPECT_NE(run_cli("--certified --json")
                .out.find("\"acceleration\":[0.5833333333333333,"
                          "1.6250000000000002]"),
            std::string::npos);
  const CliRun torque = run_cli("--certified --torque 1.2 --json");
  ASSERT_EQ(torque.status, 0) << torque.err;
  EXPECT_FALSE(parse_answer(torque.out).contains("worstError"));
}

TEST(CliCertified, BatchLineIsTheReadmeExampleByteForByte) {
  const std::string line =
      R"({"jHat":1,"bHat":0.2,"rJ":"0.2","rB":0.1,"dMax":0.2,"v":1,"aDes":1,"certified":true})";
  const std::string answer =
      R"({"torque":[1.2,1.2000000000000002],"numerator":[0.7,1.3],)"
      R"("acceleration":[0.5833333333333333,1.6250000000000002],"worstError":0.6250000000000001,)"
      R"("tightest":true})";
  const CliRun run = run_cli("--batch", line + "\n");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, answer + "\n");
  // After --certified --batch a line need not say so, and "certified": false
  // gets the plain answer, which is what --batch gives it.
  const std::string unmarked =
      R"({"jHat":1,"bHat":0.2,"rJ":"0.2","rB":0.1,"dMax":0.2,"v":1,"aDes":1})";
  const std::string plain = R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1})";
  const std::string plain_false =
      R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1,"certified":false})";
  const std::string plain_answer = run_cli("--batch", plain + "\n").out;
  EXPECT_EQ(plain_answer,
            R"({"torque":1.2,"numerator":[0.7,1.3],"acceleration":[0.5833333333333334,1.625],)"
            R"("worstError":0.625})"
            "\n");
  const CliRun both = run_cli("--certified --batch", unmarked + "\n" + plain_false + "\n");
  ASSERT_EQ(both.status, 0) << both.err;
  EXPECT_EQ(both.out, answer + "\n" + plain_answer);
  EXPECT_EQ(run_cli("--batch --certified", unmarked + "\n").out, answer + "\n");
  EXPECT_EQ(run_cli("--batch", plain_false + "\n").out, plain_answer);
  // With a torque there is no request, so no worst error.
  EXPECT_EQ(run_cli("--certified --batch",
                    R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"torque":0.2})"
                    "\n")
                .out,
            R"({"torque":[0.2,0.2],"numerator":[-0.30000000000000004,0.30000000000000004],)"
            R"("acceleration":[-0.37500000000000006,0.37500000000000006],"tightest":true})"
            "\n");
}

TEST(CliCertified, InfinitiesAreWrittenAs1e999) {
  // a_max = 1e300 / 1e-300 is beyond the doubles: DBL_MAX inside, +inf outside.
  const std::string box = R"("jMin":1e-300,"jMax":1,"bMin":0,"bMax":0,"dMin":0,"dMax":0,)"
                          R"("jHat":1,"bHat":0,"v":1)";
  const CliRun run = run_cli("--certified --batch", "{" + box + R"(,"torque":1e300})" + "\n{" +
                                                        box + R"(,"aDes":-1e300})" + "\n");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, R"({"torque":[1e+300,1e+300],"numerator":[1e+300,1e+300],)"
                     R"("acceleration":[1e+300,1e999],"tightest":true})"
                     "\n"
                     R"({"torque":[-1e+300,-1e+300],"numerator":[-1e+300,-1e+300],)"
                     R"("acceleration":[-1e999,-1e+300],"worstError":1e999,"tightest":true})"
                     "\n");
  // Plain bounds have no enclosure to widen: a worst error beyond the
  // doubles is refused like every other quantity (a_min - a_des overflows).
  const CliRun plain = run_cli(
      "--batch",
      R"({"jHat":1,"bHat":0,"jMin":0.6,"jMax":1,"bMin":0,"bMax":0,"dMin":-1.7e308,"dMax":0,)"
      R"("v":0,"aDes":1e308})"
      "\n");
  EXPECT_EQ(plain.out,
            R"j({"error":"worst error = |a_min - a_des| = |-1.1666666666666665e+308 - 1e+308| is )j"
            R"j(beyond the largest number this lab can hold (about 1.8e308)","keys":["jHat",)j"
            R"j("aDes","bHat","bMax","v","dMin","jMin"]})j"
            "\n");
}

// The seed's cases, presets and errors as --batch lines for --certified,
// each with the seed's six-decimal expectations (null for an error).
std::vector<std::pair<nlohmann::json, nlohmann::json>> seed_cases() {
  const auto& fixture = testing::seed_fixture();
  std::vector<std::pair<nlohmann::json, nlohmann::json>> all;
  for (const auto& c : fixture["cases"])
    all.emplace_back(c["params"], c.value("expect", nlohmann::json()));
  for (const auto& preset : fixture["presets"]) {
    nlohmann::json p = fixture["defaults"];
    p.update(preset["set"]);
    all.emplace_back(p, preset["expect"]);
  }
  for (const auto& error : fixture["errors"]) all.emplace_back(error["params"], nullptr);
  return all;
}

// A certified end next to the plain value: within two ulps of `scale`, the
// largest magnitude the plain evaluation rounded on its way (so that the
// cancellation in a - a_des, say, counts at a's scale).
bool near(double end, double plain, double scale) {
  scale = std::fabs(scale);
  return std::fabs(end - plain) <= 2 * (std::nextafter(scale, kInf) - scale);
}

// The seed's six-decimal display of a value lies in the six-decimal outward
// display of [lo, hi], its certified interval (lo = hi for one end of a range
// in a --batch line): the lesson's numbers are inside what certified mode shows.
bool displayed_inside(const nlohmann::json& seed_text, double lo, double hi) {
  const mpq_class shown = ref::exact_decimal(seed_text.get<std::string>());
  return ref::exact_decimal(format_down(lo, 6)) <= shown &&
         shown <= ref::exact_decimal(format_up(hi, 6));
}

TEST(CliCertified, SeedCasesEncloseTheExactValueNextToThePlainOne) {
  const auto seeds = seed_cases();
  std::string input;
  for (const auto& [parameters, expect] : seeds) input += parameters.dump() + "\n";
  const CliRun run = run_cli("--certified --batch", input);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto lines = lines_of(run.out);
  ASSERT_EQ(lines.size(), seeds.size());
  int bounded = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const auto& [parameters, expect] = seeds[i];
    SCOPED_TRACE(parameters.dump() + " -> " + lines[i]);
    const auto answer = parse_answer(lines[i]);
    const ParameterSet p = testing::parameters_from(parameters);
    const auto c = resolve_case(p);
    if (!c.ok()) {
      EXPECT_EQ(answer["error"], c.error());
      continue;
    }
    ++bounded;
    EXPECT_TRUE(answer["tightest"].get<bool>());
    const auto plain = acceleration_bounds(c.value().family, c.value().command).value();
    const ref::ExactBounds exact = ref::exact_bounds(ref::exact_parameters(p));
    const Interval torque = interval_of(answer["torque"]);
    const Interval n = interval_of(answer["numerator"]);
    const Interval a = interval_of(answer["acceleration"]);
    // The exact value inside. The plain doubles need not be: in exercises 1
    // and 2 the exact N is -1 and 0.4, certified ends themselves, while the
    // plain sums round to -0.9999999999999999 and 0.4000000000000001. Only
    // the plain acceleration range happens to lie inside for every seed case.
    EXPECT_TRUE(a.lo <= plain.acceleration.lo && plain.acceleration.hi <= a.hi);
    EXPECT_TRUE(ref::is_floor(torque.lo, exact.torque) && ref::is_ceil(torque.hi, exact.torque));
    EXPECT_TRUE(ref::is_floor(n.lo, exact.n_min) && ref::is_ceil(n.hi, exact.n_max));
    EXPECT_TRUE(ref::is_floor(a.lo, exact.a_min) && ref::is_ceil(a.hi, exact.a_max));
    const double n_scale = std::max(
        {std::fabs(plain.torque), std::fabs(plain.numerator.lo), std::fabs(plain.numerator.hi)});
    const double a_scale =
        std::max(std::fabs(plain.acceleration.lo), std::fabs(plain.acceleration.hi));
    EXPECT_TRUE(near(torque.lo, plain.torque, n_scale) && near(torque.hi, plain.torque, n_scale));
    EXPECT_TRUE(near(n.lo, plain.numerator.lo, n_scale) && near(n.hi, plain.numerator.hi, n_scale));
    EXPECT_TRUE(near(a.lo, plain.acceleration.lo, a_scale) &&
                near(a.hi, plain.acceleration.hi, a_scale));
    if (plain.worst_error) {
      const double worst = number_of(answer["worstError"]);
      EXPECT_TRUE(ref::is_ceil(worst, *exact.worst_error));
      EXPECT_TRUE(near(worst, *plain.worst_error, a_scale + std::fabs(*p.a_des)));
    }
    if (expect.is_null()) continue;
    if (expect.contains("torque")) {
      EXPECT_TRUE(displayed_inside(expect["torque"], torque.lo, torque.hi));
    }
    for (const auto& [key, got] : {std::pair{"numerator", n}, {"acceleration", a}}) {
      if (!expect.contains(key)) continue;
      EXPECT_TRUE(displayed_inside(expect[key][0], got.lo, got.lo)) << key;
      EXPECT_TRUE(displayed_inside(expect[key][1], got.hi, got.hi)) << key;
    }
    if (expect.contains("worstError")) {
      EXPECT_TRUE(displayed_inside(expect["worstError"], 0, number_of(answer["worstError"])));
    }
  }
  EXPECT_GE(bounded, 10);
}

// Random cases, each a --batch line and the doubles it stands for.
struct RandomLine {
  std::string json;
  ParameterSet parameters;
  bool must_be_tightest;  // every magnitude well inside [2^-490, 2^490]
  bool certified;         // false: the line says "certified": false
};

enum class Magnitude { lesson, dyadic, random, extreme };

class LineGenerator {
 public:
  explicit LineGenerator(std::uint64_t seed) : rng_(seed) {}

  RandomLine next() {
    magnitude_ = static_cast<Magnitude>(integer(0, 3));
    ParameterSet p = chance(0.5) ? half_widths() : explicit_ranges();
    if (chance(0.06)) break_a_rule(p);
    RandomLine line{"{", p, magnitude_ != Magnitude::extreme, !chance(0.04)};
    for (const ParameterName& name : parameter_names()) {
      if (!(p.*name.field)) continue;
      line.json += line.json.size() > 1 ? ",\"" : "\"";
      line.json.append(name.key).append("\":").append(json_number(*(p.*name.field)));
    }
    const int marked = integer(0, 2);  // said or left to --certified
    if (!line.certified) line.json += ",\"certified\":false";
    if (line.certified && marked == 0) line.json += ",\"certified\":true";
    line.json += "}";
    return line;
  }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double fraction() { return std::uniform_real_distribution<double>(0, 1)(rng_); }

  double positive() {
    switch (magnitude_) {
      case Magnitude::lesson:  // the doubles nearest short decimals
        return integer(1, 50) * (chance(0.5) ? 0.1 : 0.01);
      case Magnitude::dyadic:  // exact sums and products: zeros stay zeros
        return integer(1, 16) * 0.25;
      case Magnitude::random:
        return full_mantissa(-40, 40);
      case Magnitude::extreme:
        if (chance(0.05)) return kMax;
        if (chance(0.05)) return kTiny * integer(1, 1000);
        return full_mantissa(-1074, 1023);
    }
    return 1;
  }
  double full_mantissa(int min_exponent, int max_exponent) {
    const double mantissa = 1 + std::ldexp(static_cast<double>(rng_() >> 12), -52);
    return std::ldexp(mantissa, integer(min_exponent, max_exponent));
  }
  // A power of two in the dyadic regime, so that T0 / Jhat is exact.
  double inertia() {
    return magnitude_ == Magnitude::dyadic ? std::ldexp(1.0, integer(-2, 2)) : positive();
  }
  double zero() { return chance(0.5) ? 0.0 : -0.0; }
  double nonnegative() { return chance(0.15) ? zero() : positive(); }
  double any() { return chance(0.5) ? nonnegative() : -nonnegative(); }
  double velocity() { return chance(0.1) ? zero() : any(); }
  // A part of x: all of it, one ulp less, or a random fraction.
  double part_of(double x) {
    if (chance(0.1)) return x;
    if (chance(0.1)) return std::nextafter(x, 0.0);
    return x * fraction();
  }

  // The request or the torque: random, or putting a numerator end at zero
  // (exactly, in the dyadic regime), or between the ends (N crossing zero).
  // N = tau - B v + d, and tau = Jhat a_des + Bhat v for a request.
  void command(ParameterSet& p, Interval damping, Interval disturbance) {
    const double v = *p.velocity;
    const bool request = chance(0.5);
    const double shift = request ? *p.b_hat * v : 0;
    // The numerator's ends less T0 (Jhat a_des, or tau).
    const double lo = shift + std::min(-damping.lo * v, -damping.hi * v) + disturbance.lo;
    const double hi = shift + std::max(-damping.lo * v, -damping.hi * v) + disturbance.hi;
    const double pick = fraction();
    double t0 = any();
    if (pick < 0.2) t0 = -hi;                                           // N_max = 0
    if (pick >= 0.2 && pick < 0.4) t0 = -lo;                            // N_min = 0
    if (pick >= 0.4 && pick < 0.55) t0 = -hi + (hi - lo) * fraction();  // N_min < 0 < N_max
    if (!std::isfinite(t0)) t0 = any();  // the ends overflowed: JSON has no NaN to write
    if (request) {
      p.a_des = t0 / *p.j_hat;
    } else {
      p.torque = t0;
    }
  }

  ParameterSet half_widths() {
    ParameterSet p;
    p.j_hat = inertia();
    p.r_j = chance(0.15) ? 0 : part_of(*p.j_hat);
    p.b_hat = nonnegative();
    p.r_b = chance(0.15) ? 0 : part_of(*p.b_hat);
    p.d_max = chance(0.15) ? 0 : nonnegative();
    if (chance(0.08)) p.r_j = p.r_b = p.d_max = 0;  // a point box
    p.velocity = velocity();
    command(p, {*p.b_hat - *p.r_b, *p.b_hat + *p.r_b}, {-*p.d_max, *p.d_max});
    return p;
  }

  ParameterSet explicit_ranges() {
    ParameterSet p;
    const bool point = chance(0.08);
    p.j_min = inertia();
    p.j_max = point || chance(0.2) ? *p.j_min : *p.j_min + positive();
    p.b_min = nonnegative();
    p.b_max = point || chance(0.2) ? *p.b_min : *p.b_min + nonnegative();
    p.d_min = any();
    p.d_max = point || chance(0.2) ? *p.d_min : *p.d_min + nonnegative();
    p.j_hat = chance(0.5) ? *p.j_min : inertia();
    p.b_hat = chance(0.5) ? *p.b_max : nonnegative();
    p.velocity = velocity();
    command(p, {*p.b_min, *p.b_max}, {*p.d_min, *p.d_max});
    return p;
  }

  // Each mutation breaks one of parameters.hpp's rules, or two at once.
  void break_a_rule(ParameterSet& p) {
    switch (integer(0, 7)) {
      case 0:
        if (p.r_j) p.r_j = *p.j_hat * (chance(0.5) ? 1 : 2);  // J_min <= 0
        if (p.j_min) p.j_min = zero();
        break;
      case 1:
        if (p.r_b) p.r_b = *p.b_hat + 1;  // B_min < 0
        if (p.b_min) p.b_min = -1;
        break;
      case 2:
        p.d_max = -1;  // D < 0, or d_max < d_min
        break;
      case 3:
        if (p.j_max) p.j_max = *p.j_min / 2;  // J_max < J_min
        if (p.r_j) p.r_j = -*p.r_j - 1;
        break;
      case 4:
        p.velocity.reset();  // a missing parameter
        break;
      case 5:
        p.a_des = p.torque = 1;  // both commands
        break;
      case 6:
        p.j_hat = chance(0.5) ? kInf : -kInf;  // not finite
        break;
      case 7:
        p.r_j = 0.1;  // both box forms, or rJ with only some ranges
        p.j_min = 0.5;
        break;
    }
  }

  std::mt19937_64 rng_;
  Magnitude magnitude_ = Magnitude::lesson;
};

TEST(CliCertified, AcceptanceTwentyFiveThousandLinesAreTheExactBoundsRoundedOutward) {
  constexpr int kLines = 25'000;
  LineGenerator generate(20250611);
  std::vector<RandomLine> lines;
  std::string input;
  for (int i = 0; i < kLines; ++i) {
    lines.push_back(generate.next());
    input += lines.back().json + "\n";
  }
  const CliRun run = run_cli("--certified --batch", input);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto answers = lines_of(run.out);
  ASSERT_EQ(answers.size(), lines.size());

  int failures = 0, valid = 0, invalid = 0, tightest = 0, plain = 0, zero_ends = 0, crossing = 0;
  const auto fail = [&](std::size_t i, const std::string& what) {
    if (failures++ < 10) {
      ADD_FAILURE() << "line " << i + 1 << " " << lines[i].json << " -> " << answers[i] << ": "
                    << what;
    }
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const RandomLine& line = lines[i];
    const auto answer = parse_answer(answers[i]);
    // The verdict and message are the plain core's, whichever the mode.
    const auto c = resolve_case(line.parameters);
    if (!c.ok()) {
      ++invalid;
      if (answer.value("error", "") != c.error()) fail(i, "expected the error " + c.error());
      continue;
    }
    if (!line.certified) {
      ++plain;
      const auto bounds = acceleration_bounds(c.value().family, c.value().command);
      const bool same =
          bounds.ok()
              ? answer.contains("acceleration") &&
                    number_of(answer["acceleration"][0]) == bounds.value().acceleration.lo &&
                    number_of(answer["acceleration"][1]) == bounds.value().acceleration.hi
              : answer.value("error", "") == bounds.error();
      if (!same) fail(i, "not the plain answer");
      continue;
    }
    ++valid;
    if (answer.contains("error")) {
      fail(i, "valid input refused");
      continue;
    }
    const ref::ExactBounds e = ref::exact_bounds(ref::exact_parameters(line.parameters));
    const bool tight = answer["tightest"].get<bool>();
    tightest += tight;
    zero_ends += e.n_min == 0 || e.n_max == 0;
    crossing += e.n_min < 0 && e.n_max > 0;
    if (line.must_be_tightest && !tight) fail(i, "not tightest in the documented range");
    std::string wrong;
    const auto check = [&](const char* what, Interval got, const mpq_class& lo,
                           const mpq_class& hi) {
      const bool holds = tight ? ref::is_floor(got.lo, lo) && ref::is_ceil(got.hi, hi)
                               : ref::at_or_below(got.lo, lo) && ref::at_or_above(got.hi, hi);
      if (!holds) wrong.append(what).append(tight ? " not the outward rounding; " : " open; ");
    };
    check("torque", interval_of(answer["torque"]), e.torque, e.torque);
    check("numerator", interval_of(answer["numerator"]), e.n_min, e.n_max);
    check("acceleration", interval_of(answer["acceleration"]), e.a_min, e.a_max);
    if (answer.contains("worstError") != e.worst_error.has_value())
      wrong += "worstError presence; ";
    if (e.worst_error && answer.contains("worstError")) {
      const double w = number_of(answer["worstError"]);
      if (!(tight ? ref::is_ceil(w, *e.worst_error) : ref::at_or_above(w, *e.worst_error))) {
        wrong += "worstError; ";
      }
    }
    // And bit for bit what the core gives in-process: the CLI adds nothing.
    const auto core = certified_bounds(IntervalParameterSet::points(line.parameters));
    const Interval a = interval_of(answer["acceleration"]);
    if (!core.ok() || a.lo != core.value().acceleration.lo ||
        a.hi != core.value().acceleration.hi || tight != core.value().tightest) {
      wrong += "not the core's result; ";
    }
    if (!wrong.empty()) fail(i, wrong);
  }
  EXPECT_EQ(failures, 0);
  // The mix covers what it is meant to.
  EXPECT_GT(invalid, 500);
  EXPECT_GT(plain, 500);
  EXPECT_GT(zero_ends, 1000);
  EXPECT_GT(crossing, 1000);
  std::cout << valid << " certified lines (" << tightest << " tightest, " << zero_ends
            << " with a zero numerator end, " << crossing << " crossing zero), " << invalid
            << " invalid, " << plain << " plain\n";
}

// A short decimal such as "-12.5e-2", ".5" or "3.".
class DecimalGenerator {
 public:
  explicit DecimalGenerator(std::uint64_t seed) : rng_(seed) {}

  std::string next(bool may_be_negative) {
    const std::string digits = std::to_string(1 + rng_() % 9999);
    std::string text = may_be_negative && rng_() % 2 ? "-" : "";
    const auto point = rng_() % (digits.size() + 1);
    text.append(digits, 0, point).append(".").append(digits, point);
    if (rng_() % 2) text.append("e").append(std::to_string(static_cast<int>(rng_() % 5) - 3));
    return text;
  }

  bool chance() { return rng_() % 2 == 0; }

 private:
  std::mt19937_64 rng_;
};

// A value of a --batch line: a decimal string, or a number (the double).
struct Typed {
  std::string key;
  std::string text;
  bool as_number;
  [[nodiscard]] mpq_class exact() const {
    return as_number ? mpq_class(std::strtod(text.c_str(), nullptr)) : ref::exact_decimal(text);
  }
};

ref::ExactParameters exact_parameters(const std::vector<Typed>& typed) {
  using E = ref::ExactParameters;
  // ExactParameters's fields in the order of parameter_names().
  constexpr std::optional<mpq_class> E::*fields[] = {
      &E::j_hat, &E::b_hat, &E::r_j,   &E::r_b,      &E::d_max, &E::j_min, &E::j_max,
      &E::b_min, &E::b_max, &E::d_min, &E::velocity, &E::a_des, &E::torque};
  E e;
  for (const Typed& value : typed) {
    for (std::size_t k = 0; k < parameter_names().size(); ++k) {
      if (parameter_names()[k].key == value.key) e.*fields[k] = value.exact();
    }
  }
  return e;
}

TEST(CliCertified, DecimalStringLinesEncloseTheExactDecimalAnswer) {
  constexpr int kLines = 4000;
  DecimalGenerator decimal(77);
  std::vector<std::vector<Typed>> lines;
  std::string input;
  for (int i = 0; i < kLines; ++i) {
    // Valid by a margin: Jhat above twice rJ, Bhat above twice rB, ranges ordered.
    std::vector<Typed> line;
    const auto add = [&](const char* key, const std::string& text) {
      line.push_back({key, text, decimal.chance() && decimal.chance()});
    };
    // A half-width under half the nominal, or zero when none comes quickly.
    const auto smaller = [&](const std::string& than) {
      for (int tries = 0; tries < 20; ++tries) {
        std::string text = decimal.next(false);
        if (ref::exact_decimal(text) * 2 < ref::exact_decimal(than)) return text;
      }
      return std::string("0");
    };
    const auto ordered = [&](const char* lo, const char* hi, bool negative) {
      auto a = decimal.next(negative), b = decimal.next(negative);
      if (ref::exact_decimal(a) > ref::exact_decimal(b)) std::swap(a, b);
      add(lo, a);
      add(hi, b);
    };
    const std::string j_hat = decimal.next(false), b_hat = decimal.next(false);
    add("jHat", j_hat);
    add("bHat", b_hat);
    add("v", decimal.next(true));
    if (decimal.chance()) {
      add("rJ", smaller(j_hat));
      add("rB", smaller(b_hat));
      add("dMax", decimal.next(false));
    } else {
      ordered("jMin", "jMax", false);
      ordered("bMin", "bMax", false);
      ordered("dMin", "dMax", true);
    }
    add(decimal.chance() ? "aDes" : "torque", decimal.next(true));
    std::string json = "{\"certified\":true";
    for (Typed& value : line) {
      json += ",\"" + value.key + "\":";
      if (value.as_number) {
        // What the JSON number means: the double nearest the text.
        value.text = shortest_text(std::strtod(value.text.c_str(), nullptr));
        json += value.text;
      } else {
        json += "\"" + value.text + "\"";
      }
    }
    input += json + "}\n";
    lines.push_back(line);
  }
  const CliRun run = run_cli("--batch", input);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto answers = lines_of(run.out);
  ASSERT_EQ(answers.size(), lines.size());
  int failures = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto answer = parse_answer(answers[i]);
    if (answer.contains("error")) {
      if (failures++ < 10) ADD_FAILURE() << "line " << i + 1 << " refused: " << answers[i];
      continue;
    }
    const ref::ExactBounds exact = ref::exact_bounds(exact_parameters(lines[i]));
    const auto encloses = [&](const nlohmann::json& got, const mpq_class& lo, const mpq_class& hi) {
      const Interval g = interval_of(got);
      return ref::at_or_below(g.lo, lo) && ref::at_or_above(g.hi, hi);
    };
    const bool holds = encloses(answer["torque"], exact.torque, exact.torque) &&
                       encloses(answer["numerator"], exact.n_min, exact.n_max) &&
                       encloses(answer["acceleration"], exact.a_min, exact.a_max) &&
                       (!exact.worst_error ||
                        ref::at_or_above(number_of(answer["worstError"]), *exact.worst_error));
    if (!holds && failures++ < 10) ADD_FAILURE() << "line " << i + 1 << ": " << answers[i];
  }
  EXPECT_EQ(failures, 0);
}

TEST(CliCertified, ErrorsNameTheParameterOrTheRule) {
  const std::string good = R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1)";
  struct Bad {
    std::string line;
    std::string message;
    std::vector<std::string> keys;
  };
  const std::vector<Bad> bad = {
      {good + R"(,"rJ":"0,2","certified":true})", "duplicate parameter rJ", {"rJ"}},
      {R"({"jHat":1,"bHat":0.2,"rJ":"0,2","certified":true})",
       R"(rJ: expected a decimal number such as 0.2 or -1.5e-3, got "0,2")",
       {"rJ"}},
      {R"({"certified":true,"v":"1e"})",
       R"(v: expected a decimal number such as 0.2 or -1.5e-3, got "1e")",
       {"v"}},
      {good + R"(,"certified":"true"})",
       "certified must be true or false, got string",
       {"certified"}},
      {good + R"(,"certified":1})", "certified must be true or false, got number", {"certified"}},
      {good + R"(,"certified":true,"certified":false})", "duplicate key certified", {"certified"}},
      {R"({"certified":true,"v":true})",
       "v must be a number or a decimal string, got boolean",
       {"v"}},
      {R"({"certified":true,"rj":1})", "unknown parameter rj", {}},
      {R"({"jHat":"1","bHat":0.2,"rJ":"1","rB":0.1,"dMax":0.2,"v":1,"aDes":1,"certified":true})",
       "J_min = Jhat - rJ = 1 - 1 = 0 must be > 0",
       {"jHat", "rJ"}},
      {R"({"jHat":1,"bHat":0.2,"rJ":"0.9999999999999999","rB":0.1,"dMax":0.2,"v":1,"aDes":1,)"
       R"("certified":true})",
       "J_min = Jhat - rJ = 1 - 0.9999999999999999 = 1e-16, but certified bounds must hold for "
       "the doubles next to the typed numbers too, which give J_min = Jhat - rJ = 1 - 1 = 0; "
       "J_min must be > 0",
       {"jHat", "rJ"}},
      {R"({"jHat":1,"bHat":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1,"certified":true})",
       "missing parameter rJ",
       {"rJ"}},
      // A plain line reads numbers only, as before.
      {R"({"jHat":"1","certified":false})", "jHat must be a number, got string", {"jHat"}},
      {R"({"jHat":"1"})", "jHat must be a number, got string", {"jHat"}},
  };
  std::string input;
  for (const Bad& b : bad) input += b.line + "\n";
  const CliRun run = run_cli("--batch", input);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto lines = lines_of(run.out);
  ASSERT_EQ(lines.size(), bad.size());
  for (std::size_t i = 0; i < bad.size(); ++i) {
    EXPECT_EQ(lines[i], nlohmann::json({{"error", bad[i].message}, {"keys", bad[i].keys}}).dump())
        << bad[i].line;
  }

  const std::vector<std::pair<std::string, std::string>> usages = {
      {"--certified --r-j 0,2",
       R"(rJ: expected a decimal number such as 0.2 or -1.5e-3, got "0,2")"},
      {"--certified --v inf", R"(v: expected a decimal number such as 0.2 or -1.5e-3, got "inf")"},
      {"--certified --r-j 1", "J_min = Jhat - rJ = 1 - 1 = 0 must be > 0"},
      {"--certified --a-des 1 --torque 1", "give either aDes or torque, not both"},
      {"--certified --actual-j 1 --actual-b 0.2 --actual-d 0",
       "--certified bounds the whole box; a selected model (--actual-*, --s-*) is not part of it"},
      {"--s-j 0 --s-b 0 --s-d 0 --certified",
       "--certified bounds the whole box; a selected model (--actual-*, --s-*) is not part of it"},
      {"--certified --trajectory -",
       "--trajectory has no certified mode: its bounds are the plain ones"},
      {"--certified --example", "--example takes no other options"},
      {"--example --certified", "--example takes no other options"},
      {"--certified --batch --json", "--batch takes no other options but --certified"},
      {"--certified --frobnicate", "unknown option --frobnicate"},
      {"--v 1,5", "--v expects a number, got '1,5'"},
  };
  for (const auto& [args, message] : usages) {
    const CliRun usage = run_cli(args, "v,a_des\n1,1\n");
    EXPECT_EQ(usage.status, 2) << args;
    EXPECT_EQ(usage.err, "accel-bounds: " + message + "\n(see accel-bounds --help)\n") << args;
    EXPECT_TRUE(usage.out.empty()) << args;
  }
  const CliRun help = run_cli("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("accel-bounds --certified [box] [state] [--json]"), std::string::npos);
  EXPECT_NE(help.out.find("accel-bounds [--certified] --batch"), std::string::npos);
  EXPECT_EQ(run_cli("--certified --r-j 0.1 --v -2.5e0 --a-des .5 --json").status, 0);
}

}  // namespace
}  // namespace accel
