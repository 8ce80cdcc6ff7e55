// The accel-bounds CLI as a user runs it: --example, --batch, flags, errors.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "accel/number_text.hpp"
#include "accel/parameters.hpp"
#include "cli_run.hpp"
#include "fixtures.hpp"

namespace accel {
namespace {

using testing::CliRun;
using testing::lines_of;
using testing::read_file;
using testing::run_cli;
using testing::scratch;

TEST(Cli, ExamplePrintsTheLessonsExpectedOutput) {
  const CliRun run = run_cli("--example");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out, read_file(testing::fixture_path("seed_example_output.txt")));
}

TEST(Cli, TheFixtureCopyOfTheExpectedOutputIsTheLessonsText) {
  const std::string seed = read_file(std::string(ACCEL_FIXTURES_DIR) +
                                     "/../../../shared/seed/model-uncertainty-explainer.txt");
  if (seed.empty()) GTEST_SKIP() << "the lesson's text is not beside this checkout";
  const std::string marker = "Expected output:\n";
  const auto start = seed.find(marker) + marker.size();
  const auto end = seed.find('\n', seed.find("outside-box inertia 0.1", start)) + 1;
  EXPECT_EQ(seed.substr(start, end - start),
            read_file(testing::fixture_path("seed_example_output.txt")));
}

TEST(Cli, BatchAnswersEveryLineInOrderWithRoundTripNumbers) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  std::string input;
  std::vector<Case> cases;
  for (int i = 0; i < 2000; ++i) {
    const double j_hat = 0.1 + 5 * unit(rng), b_hat = 2 * unit(rng);
    nlohmann::json line = {{"jHat", j_hat},
                           {"bHat", b_hat},
                           {"rJ", 0.9 * j_hat * unit(rng)},
                           {"rB", b_hat * unit(rng)},
                           {"dMax", unit(rng)},
                           {"v", 10 * unit(rng) - 5},
                           {"aDes", 10 * unit(rng) - 5}};
    input += line.dump() + "\n";
    cases.push_back(resolve_case(testing::parameters_from(line)).value());
  }
  const CliRun run = run_cli("--batch", input);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto lines = lines_of(run.out);
  ASSERT_EQ(lines.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto expected = acceleration_bounds(cases[i].family, cases[i].command).value();
    const auto got = nlohmann::json::parse(lines[i]);
    ASSERT_EQ(got["torque"].get<double>(), expected.torque);
    ASSERT_EQ(got["numerator"][0].get<double>(), expected.numerator.lo);
    ASSERT_EQ(got["numerator"][1].get<double>(), expected.numerator.hi);
    ASSERT_EQ(got["acceleration"][0].get<double>(), expected.acceleration.lo);
    ASSERT_EQ(got["acceleration"][1].get<double>(), expected.acceleration.hi);
    ASSERT_EQ(got["worstError"].get<double>(), *expected.worst_error);
  }
}

TEST(Cli, BatchGivesAnErrorLineForEachBadLineAndGoesOn) {
  const std::string good = R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1})";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"not json", "malformed JSON line: expected '{' at column 1"},
      {"", "malformed JSON line: expected '{' at column 1"},
      {R"({"jHat":1,)", "malformed JSON line: expected a key in double quotes at column 11"},
      {R"({"jHat":01})", "malformed JSON line: expected ',' or '}' at column 10"},
      {R"({"jHat":[1]})",
       "malformed JSON line: expected a number, true, false or a string at column 9"},
      {R"({"rj":1})", "unknown parameter rj"},
      {"{\"r\xe9\":1}", "malformed JSON line: invalid UTF-8 in a string at column 5"},
      {R"({"r\u00e9":1})", "unknown parameter r\xc3\xa9"},
      {R"({"jHat":1,"jHat":2})", "duplicate parameter jHat"},
      {R"({"jHat":"1"})", "jHat must be a number, got string"},
      {R"({"v":true})", "v must be a number, got boolean"},
      {R"({"jHat":1,"bHat":0.2,"rJ":1,"rB":0.1,"dMax":0.2,"v":1,"aDes":1})",
       "J_min = Jhat - rJ must be > 0, got 0"},
      {R"({"jHat":1e999,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1})",
       "Jhat must be finite, got inf"},
  };
  std::string input;
  for (const auto& [line, message] : bad) input += line + "\n" + good + "\n";
  const CliRun run = run_cli("--batch", input);
  ASSERT_EQ(run.status, 0);
  const auto lines = lines_of(run.out);
  ASSERT_EQ(lines.size(), 2 * bad.size());
  for (std::size_t i = 0; i < bad.size(); ++i) {
    EXPECT_EQ(nlohmann::json::parse(lines[2 * i])["error"], bad[i].second) << bad[i].first;
    EXPECT_EQ(nlohmann::json::parse(lines[2 * i + 1])["acceleration"][0], 0.7 / 1.2);
  }
}

TEST(Cli, BatchAnswersAMillionLines) {
  const std::string line = R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":-1})";
  std::string input;
  input.reserve(1'000'000 * (line.size() + 1));
  for (int i = 0; i < 1'000'000; ++i) input += line + '\n';
  const CliRun run = run_cli("--batch", input);
  ASSERT_EQ(run.status, 0);
  const Case c = resolve_case(testing::parameters_from(nlohmann::json::parse(line))).value();
  const auto bounds = acceleration_bounds(c.family, c.command).value();
  const std::string expected = "{\"torque\":-0.8,\"numerator\":[" +
                               shortest_text(bounds.numerator.lo) + "," +
                               shortest_text(bounds.numerator.hi) + "],\"acceleration\":[" +
                               shortest_text(bounds.acceleration.lo) + "," +
                               shortest_text(bounds.acceleration.hi) + "],\"worstError\":0.625}";
  std::size_t count = 0;
  std::istringstream out(run.out);
  for (std::string answer; std::getline(out, answer); ++count) {
    if (answer != expected) FAIL() << "line " << count + 1 << ": " << answer;
  }
  EXPECT_EQ(count, 1'000'000u);
}

TEST(Cli, FlagsGiveTheReportAndJson) {
  const CliRun report = run_cli("--a-des -1 --s-j -1 --s-b -1 --s-d 1");
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_NE(report.out.find("Acceleration range: a in [-1.625000, -0.583333] rad/s²"),
            std::string::npos);
  EXPECT_NE(report.out.find("N_min/J_min = -1.625000  <- a_min"), std::string::npos);
  EXPECT_NE(report.out.find("Worst absolute error: 0.625000 rad/s²"), std::string::npos);

  const CliRun json = run_cli("--actual-j 0.1 --actual-b 0.2 --actual-d 0 --json");
  ASSERT_EQ(json.status, 0) << json.err;
  const auto parsed = nlohmann::json::parse(json.out);
  EXPECT_EQ(testing::six_decimals(parsed["selected"]["acceleration"]), "10.000000");
  EXPECT_FALSE(parsed["selected"]["insideBox"].get<bool>());
  EXPECT_FALSE(parsed["selected"]["inside"]["inertia"].get<bool>());
  EXPECT_EQ(parsed["candidates"].size(), 4u);

  const CliRun ranges =
      run_cli("--j-min 0.8 --j-max 1.2 --b-min 0.1 --b-max 0.3 --d-min -0.2 --d-max 0.2 --json");
  ASSERT_EQ(ranges.status, 0) << ranges.err;
  EXPECT_EQ(nlohmann::json::parse(ranges.out)["acceleration"][0], 0.7 / 1.2);

  const CliRun torque = run_cli("--torque 1.2 --json");
  ASSERT_EQ(torque.status, 0) << torque.err;
  EXPECT_FALSE(nlohmann::json::parse(torque.out).contains("worstError"));
}

TEST(Cli, InvalidInputExitsWithTwoAndNamesTheRule) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--r-j 1", "J_min = Jhat - rJ must be > 0, got 0"},
      {"--r-b 0.3", "B_min = Bhat - rB must be >= 0, got -0.09999999999999998"},
      {"--d-max -1", "D must be >= 0, got -1"},
      {"--v abc", "--v expects a number, got 'abc'"},
      {"--v", "--v expects a number"},
      {"--frobnicate 1", "unknown option --frobnicate"},
      {"--a-des 1 --torque 1", "give either aDes or torque, not both"},
      {"--actual-j 1",
       "give all of --actual-j, --actual-b, --actual-d or all of --s-j, --s-b, --s-d"},
      {"--s-j 2 --s-b 0 --s-d 0", "sJ must be in [-1, 1], got 2"},
      {"--actual-j 0 --actual-b 0 --actual-d 0", "actual J must be > 0, got 0"},
      {"--example --json", "--example takes no other options"},
  };
  for (const auto& [args, message] : cases) {
    const CliRun run = run_cli(args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_NE(run.err.find("accel-bounds: " + message + "\n"), std::string::npos)
        << args << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << args;
  }
  EXPECT_EQ(run_cli("--help").status, 0);
}

std::vector<double> csv_numbers(const std::string& line) {
  std::vector<double> numbers;
  std::istringstream fields(line);
  for (std::string field; std::getline(fields, field, ',');) numbers.push_back(std::stod(field));
  return numbers;
}

TEST(Cli, TrajectoryGivesEverySamplesBoundAsCsv) {
  const ModelFamily family = family_from_half_widths({2, 0.5, 0.5, 0.25, 0.1}).value();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> sample(-5, 5);
  std::string csv = "v,a_des\r\n";  // either line ending
  std::vector<std::pair<double, double>> samples;
  for (int i = 0; i < 2000; ++i) {
    samples.emplace_back(sample(rng), sample(rng));
    csv += shortest_text(samples.back().first) + "," + shortest_text(samples.back().second) + "\n";
  }
  // The file by name; run_cli writes the input to scratch("in").
  const CliRun run = run_cli("--trajectory " + scratch("in") +
                                 " --j-hat 2 --b-hat 0.5 --r-j 0.5 --r-b 0.25 "
                                 "--d-max 0.1",
                             csv);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto lines = lines_of(run.out);
  ASSERT_EQ(lines.size(), samples.size() + 1);
  EXPECT_EQ(lines[0], "v,a_des,torque,a_min,a_max,worst_error");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto [v, a_des] = samples[i];
    const auto expected =
        acceleration_bounds(family, nominal_command(family, v, a_des).value()).value();
    const std::vector<double> expected_line{v,
                                            a_des,
                                            expected.torque,
                                            expected.acceleration.lo,
                                            expected.acceleration.hi,
                                            *expected.worst_error};
    ASSERT_EQ(csv_numbers(lines[i + 1]), expected_line) << "line " << i + 2;
  }
}

TEST(Cli, TrajectoryErrorsNameTheLineOrTheSample) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"", "stdin: line 1: expected the header v,a_des, got ''"},
      {"a_des,v\n1,1\n", "stdin: line 1: expected the header v,a_des, got 'a_des,v'"},
      {"v,a_des\n1,1\n\n1,1\n", "stdin: line 3: expected two numbers v,a_des, got ''"},
      {"v,a_des\n1,1\n1,1,1\n", "stdin: line 3: expected two numbers v,a_des, got '1,1,1'"},
      {"v,a_des\n1,1\n1,1\nnan,1\n", "stdin: v[2] must be finite, got nan"},
  };
  for (const auto& [csv, message] : files) {
    const CliRun run = run_cli("--trajectory -", csv);
    EXPECT_EQ(run.status, 2) << csv;
    EXPECT_NE(run.err.find("accel-bounds: " + message + "\n"), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty()) << csv;
  }
  const std::vector<std::pair<std::string, std::string>> usages = {
      {"--trajectory", "--trajectory expects a file name (- for stdin)"},
      {"--trajectory - --a-des 1",
       "--trajectory takes only the box options: v and a_des come from the file"},
      {"--trajectory - --r-j 1", "J_min = Jhat - rJ must be > 0, got 0"},
      {"--trajectory " + scratch("missing"), "cannot read " + scratch("missing")},
  };
  for (const auto& [args, message] : usages) {
    const CliRun run = run_cli(args, "v,a_des\n1,1\n");
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_NE(run.err.find("accel-bounds: " + message + "\n"), std::string::npos) << run.err;
  }
}

}  // namespace
}  // namespace accel
