// accel-bounds beyond the box, as a user runs it: --batch lines and flags
// from the shared fixture (tests/fixtures/beyond_box_cases.json) give the
// core's doubles bit for bit (plain and certified), today's lines stay as
// they were, and every bad input is the core's message with its keys.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "accel/beyond_box.hpp"
#include "cli_run.hpp"
#include "fixtures.hpp"

namespace accel {
namespace {

using nlohmann::json;
using testing::lines_of;
using testing::run_cli;

const json& fixture() { return testing::beyond_box_fixture(); }
BeyondBoxParameters parameters_from(const json& params) {
  return testing::beyond_box_parameters_from(params);
}

json pair(Interval i) { return json::array({i.lo, i.hi}); }

// The JSON the CLI must print for the core's answer.
json expected(const BeyondBoxBounds& b) {
  json out = {{"torque", b.torque}, {"acceleration", pair(b.acceleration)}};
  if (b.torque_range) out["torqueRange"] = pair(*b.torque_range);
  if (b.worst_error) out["worstError"] = *b.worst_error;
  out["pieces"] = json::array();
  for (const Interval& piece : b.pieces) out["pieces"].push_back(pair(piece));
  return out;
}

json expected(const CertifiedBeyondBoxBounds& b) {
  json out = {{"torque", pair(b.torque)}, {"acceleration", pair(b.acceleration)}};
  if (b.torque_range) out["torqueRange"] = pair(*b.torque_range);
  if (b.worst_error) out["worstError"] = *b.worst_error;
  out["pieces"] = json::array();
  for (const Interval& piece : b.pieces) out["pieces"].push_back(pair(piece));
  out["tightest"] = b.tightest;
  return out;
}

TEST(CliBeyondBox, BatchGivesTheCoresDoublesForEveryFixtureCase) {
  std::string input;
  for (const json& c : fixture().at("cases")) {
    input += c.at("params").dump() + "\n";
    json certified = c.at("params");
    certified["certified"] = true;
    input += certified.dump() + "\n";
  }
  const auto run = run_cli("--batch", input);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto lines = lines_of(run.out);
  ASSERT_EQ(lines.size(), 2 * fixture().at("cases").size());
  std::size_t i = 0;
  for (const json& c : fixture().at("cases")) {
    SCOPED_TRACE(c.at("name").get<std::string>());
    const BeyondBoxParameters p = parameters_from(c.at("params"));
    // Numbers in shortest round-trip text, so parsing back gives the same doubles.
    EXPECT_EQ(json::parse(lines[i++]), expected(beyond_box_bounds(p).value()));
    EXPECT_EQ(
        json::parse(lines[i++]),
        expected(certified_beyond_box_bounds(IntervalBeyondBoxParameters::points(p)).value()));
  }
}

TEST(CliBeyondBox, TodaysLinesKeepTheirAnswerAndDefaultsGiveTheSameDoubles) {
  const std::string today = R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":-1})";
  const std::string with_defaults =
      R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":-1,"fcMin":0,"fcMax":0,"fcHat":0,"vErr":0})";
  const auto run = run_cli("--batch", today + "\n" + with_defaults + "\n");
  const auto lines = lines_of(run.out);
  ASSERT_EQ(lines.size(), 2U);
  EXPECT_EQ(
      lines[0],
      R"({"torque":-0.8,"numerator":[-1.3,-0.7],"acceleration":[-1.625,-0.5833333333333334],"worstError":0.625})");
  EXPECT_EQ(
      lines[1],
      R"({"torque":-0.8,"acceleration":[-1.625,-0.5833333333333334],"worstError":0.625,"pieces":[[-1.625,-0.5833333333333334]]})");
}

TEST(CliBeyondBox, FlagsGiveTheReportAndJson) {
  const std::string flags =
      "--j-hat 1 --r-j 0.2 --b-hat 0.2 --r-b 0.1 --d-max 0.05 --v-measured 0.02 --v-err 0.1 "
      "--fc-min 0.3 --fc-max 0.4 --a-des 0.5";
  const auto report = run_cli(flags);
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_NE(report.out.find("Pieces: [0.015000, 0.317500] ∪ [0.628333, 1.222500] rad/s²"),
            std::string::npos)
      << report.out;
  EXPECT_NE(report.out.find("The set is disconnected"), std::string::npos);
  const auto as_json = run_cli(flags + " --json");
  const BeyondBoxParameters p = parameters_from(fixture().at("cases")[0].at("params"));
  EXPECT_EQ(json::parse(as_json.out), expected(beyond_box_bounds(p).value()));
  const auto certified = run_cli(flags + " --certified");
  EXPECT_NE(certified.out.find("Pieces: [0.014999, 0.317501] ∪ [0.628333, 1.222501] rad/s²"),
            std::string::npos)
      << certified.out;
}

TEST(CliBeyondBox, EveryBadInputIsTheCoresMessageWithItsKeys) {
  std::string input;
  for (const json& c : fixture().at("errors")) input += c.at("params").dump() + "\n";
  const auto lines = lines_of(run_cli("--batch", input).out);
  ASSERT_EQ(lines.size(), fixture().at("errors").size());
  std::size_t i = 0;
  for (const json& c : fixture().at("errors")) {
    const json answer = json::parse(lines[i++]);
    EXPECT_EQ(answer.at("error"), c.at("message"));
    EXPECT_EQ(answer.at("keys"), c.at("keys"));
  }
  const auto both = run_cli("--v 1 --v-measured 1");
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("give either v (the true speed) or vMeasured"), std::string::npos);
  const auto text = lines_of(run_cli("--batch", R"({"jHat":1,"fcMin":"x"})"
                                                "\n")
                                 .out);
  EXPECT_EQ(json::parse(text.at(0)).at("error"), "fcMin must be a number, got string");
}

}  // namespace
}  // namespace accel
