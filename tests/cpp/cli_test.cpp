// The accel-bounds CLI as a user runs it: --example, --batch, flags, errors.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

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
  struct Bad {
    std::string line;
    std::string message;
    std::vector<std::string> keys;
  };
  const std::vector<Bad> bad = {
      {"not json", "malformed JSON line: expected '{' at column 1", {}},
      {"", "malformed JSON line: expected '{' at column 1", {}},
      {R"({"jHat":1,)", "malformed JSON line: expected a key in double quotes at column 11", {}},
      {R"({"jHat":01})", "malformed JSON line: expected ',' or '}' at column 10", {}},
      {R"({"jHat":[1]})",
       "malformed JSON line: expected a number, true, false or a string at column 9",
       {}},
      {R"({"rj":1})", "unknown parameter rj", {}},
      // A bad byte inside a string is reported at its own column.
      {"{\"r\xe9\":1}", "malformed JSON line: invalid UTF-8 in a string at column 4", {}},
      {"{\"r\x01\":1}", "malformed JSON line: a control character in a string at column 4", {}},
      {R"({"r\q":1})", "malformed JSON line: a bad escape in a string at column 4", {}},
      {R"({"r\u12":1})", "malformed JSON line: a bad \\u escape at column 4", {}},
      {R"({"\ud83d":1})", "malformed JSON line: a lone surrogate \\u escape at column 3", {}},
      {R"({"\ude00\ud83d":1})", "malformed JSON line: a lone surrogate \\u escape at column 3", {}},
      {R"({"r\u00e9":1})", "unknown parameter r\xc3\xa9", {}},
      // A surrogate pair is one code point, here U+1F600.
      {R"({"\ud83d\ude00":1})", "unknown parameter \xf0\x9f\x98\x80", {}},
      {R"({"jHat":1,"jHat":2})", "duplicate parameter jHat", {"jHat"}},
      {R"({"jHat":"1"})", "jHat must be a number, got string", {"jHat"}},
      {R"({"v":true})", "v must be a number, got boolean", {"v"}},
      // Unknown keys first, as the JS API; then the values in the core's key order.
      {R"({"v":true,"jHat":"1","rj":1})", "unknown parameter rj", {}},
      {R"({"v":true,"jHat":"1"})", "jHat must be a number, got string", {"jHat"}},
      {R"({"jHat":1,"bHat":0.2,"rJ":1,"rB":0.1,"dMax":0.2,"v":1,"aDes":1})",
       "J_min = Jhat - rJ = 1 - 1 = 0 must be > 0",
       {"jHat", "rJ"}},
      {R"({"jHat":1e999,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1})",
       "Jhat is beyond the largest number this lab can hold (about 1.8e308)",
       {"jHat"}},
      {R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1e-400})",
       "aDes = 1e-400 is closer to 0 than the smallest number this lab can hold (about "
       "4.9e-324); give 0 or a larger number",
       {"aDes"}},
  };
  std::string input;
  for (const Bad& b : bad) input += b.line + "\n" + good + "\n";
  const CliRun run = run_cli("--batch", input);
  ASSERT_EQ(run.status, 0);
  const auto lines = lines_of(run.out);
  ASSERT_EQ(lines.size(), 2 * bad.size());
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const auto answer = nlohmann::json::parse(lines[2 * i]);
    EXPECT_EQ(answer["error"], bad[i].message) << bad[i].line;
    EXPECT_EQ(answer["keys"], bad[i].keys) << bad[i].line;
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
      {"--r-j 1", "J_min = Jhat - rJ = 1 - 1 = 0 must be > 0"},
      {"--r-b 0.3", "B_min = Bhat - rB = 0.2 - 0.3 = -0.1 must be >= 0"},
      {"--d-max -1", "D = -1 must be >= 0"},
      {"--v abc", "--v expects a number, got 'abc'"},
      {"--v", "--v expects a number"},
      {"--frobnicate 1", "unknown option --frobnicate"},
      {"--a-des 1 --torque 1", "give either aDes or torque, not both"},
      {"--actual-j 1",
       "give all of --actual-j, --actual-b, --actual-d or all of --s-j, --s-b, --s-d"},
      {"--s-j 2 --s-b 0 --s-d 0", "sJ = 2 must be in [-1, 1]"},
      {"--actual-j 0 --actual-b 0 --actual-d 0", "actual J = 0 must be > 0"},
      {"--example --json", "--example takes no other options"},
      // A repeat is refused, as --batch refuses a repeated key.
      {"--r-j 0.2 --r-j 0.3", "--r-j is given twice (0.2, then 0.3); give each option once"},
      {"--s-j 0 --s-b 0 --s-d 0 --s-j 1", "--s-j is given twice; give each option once"},
      {"--trajectory - --trajectory -", "--trajectory is given twice; give it once"},
      // Every layer reads 1e400 as beyond the doubles and refuses 1e-400 alike.
      {"--v 1e400", "v is beyond the largest number this lab can hold (about 1.8e308)"},
      {"--a-des -1e-400",
       "--a-des = -1e-400 is closer to 0 than the smallest number this lab can hold (about "
       "4.9e-324); give 0 or a larger number"},
      // The first rule broken in the core's order, whatever the order typed:
      // the JS API names the same one.
      {"--v 1e400 --r-j -1", "v is beyond the largest number this lab can hold (about 1.8e308)"},
      {"--d-max -1 --r-j -1", "rJ = -1 must be >= 0"},
      {"--v abc --r-j xyz", "--r-j expects a number, got 'xyz'"},
  };
  for (const auto& [args, message] : cases) {
    const CliRun run = run_cli(args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_NE(run.err.find("accel-bounds: " + message + "\n"), std::string::npos)
        << args << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << args;
  }
  EXPECT_EQ(run_cli("--help").status, 0);
  // With --json the error is a JSON line on stdout as well, with its keys.
  const CliRun json = run_cli("--json --r-j 1");
  EXPECT_EQ(json.status, 2);
  EXPECT_EQ(json.out,
            R"({"error":"J_min = Jhat - rJ = 1 - 1 = 0 must be > 0","keys":["jHat","rJ"]})"
            "\n");
  EXPECT_EQ(run_cli("--json --v 1e-400").out,
            R"j({"error":"--v = 1e-400 is closer to 0 than the smallest number this lab can hold )j"
            R"j((about 4.9e-324); give 0 or a larger number","keys":["v"]})j"
            "\n");
}

TEST(Cli, TheReportPrintsSixDecimalsOrScientificNotation) {
  const auto line = [](const std::string& args, const std::string& start) {
    const CliRun run = run_cli(args);
    EXPECT_EQ(run.status, 0) << args << ": " << run.err;
    for (const std::string& l : lines_of(run.out)) {
      if (l.rfind(start, 0) == 0) return l;
    }
    return std::string("no line ") + start;
  };
  EXPECT_EQ(line("--a-des 1e100", "State:"),
            "State: v = 1.000000 rad/s, a_des = 1.000000e+100 rad/s²");
  EXPECT_EQ(line("--a-des 1e100", "Acceleration range:"),
            "Acceleration range: a in [8.333333e+99, 1.250000e+100] rad/s²");
  EXPECT_EQ(line("--a-des 1e300", "Command:"),
            "Command: tau = Jhat a_des + Bhat v = 1.000000e+300 N·m");
  EXPECT_EQ(line("--a-des -1e300", "Worst absolute error:"),
            "Worst absolute error: 2.500000e+299 rad/s²");
  EXPECT_EQ(line("--torque -1e300", "Numerator range:"),
            "Numerator range: N = tau - B v + d in [-1.000000e+300, -1.000000e+300] N·m");
  // Below 1e6 six decimals, as the lesson prints them; below 1e-4, away from
  // zero, scientific again, as the page prints them, rather than 0.000000.
  EXPECT_EQ(line("--a-des 123456.5", "State:"),
            "State: v = 1.000000 rad/s, a_des = 123456.500000 rad/s²");
  EXPECT_EQ(line("--a-des 1e-300 --v 0 --r-b 0 --d-max 0", "Acceleration range:"),
            "Acceleration range: a in [8.333333e-301, 1.250000e-300] rad/s²");
  EXPECT_EQ(line("--a-des -1e-300 --v 0 --r-b 0 --d-max 0", "Acceleration range:"),
            "Acceleration range: a in [-1.250000e-300, -8.333333e-301] rad/s²");
  EXPECT_EQ(line("--a-des 0", "Acceleration range:"),
            "Acceleration range: a in [-0.375000, 0.375000] rad/s²");
  // Certified ends rounded outward in either notation.
  EXPECT_EQ(
      line("--certified --a-des 1e100", "State:"),
      "State: v in [1.000000, 1.000000] rad/s, a_des in [9.999999e+99, 1.000001e+100] rad/s²");
  EXPECT_EQ(line("--certified --a-des -1e300 --r-j 0 --r-b 0 --d-max 0", "Acceleration range:"),
            "Acceleration range: a in [-1.000001e+300, -9.999999e+299] rad/s²");
  EXPECT_EQ(line("--certified --a-des 1e-300 --v 0 --r-b 0 --d-max 0", "Acceleration range:"),
            "Acceleration range: a in [8.333333e-301, 1.250001e-300] rad/s²");
  EXPECT_EQ(line("--certified --a-des 1e-300 --v 0 --r-b 0 --d-max 0", "Worst absolute error:"),
            "Worst absolute error: at most 2.500001e-301 rad/s²");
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
      {"v,a_des\n1,1\n1,1e-400\n",
       "stdin: line 3: a_des = 1e-400 is closer to 0 than the smallest number this lab can hold "
       "(about 4.9e-324); give 0 or a larger number"},
      {"v,a_des\n1,1\n1,1\nnan,1\n", "stdin: sample 2: v must be a number, got nan"},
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
      {"--trajectory - --r-j 1", "J_min = Jhat - rJ = 1 - 1 = 0 must be > 0"},
      {"--trajectory " + scratch("missing"), "cannot read " + scratch("missing")},
  };
  for (const auto& [args, message] : usages) {
    const CliRun run = run_cli(args, "v,a_des\n1,1\n");
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_NE(run.err.find("accel-bounds: " + message + "\n"), std::string::npos) << run.err;
  }
}

TEST(Cli, TrajectoryFilesMayEndWithBlankLines) {
  for (const std::string ending : {"\n", "\n\n", "\r\n\r\n", "\n\n\n", ""}) {
    const CliRun run = run_cli("--trajectory -", "v,a_des\n1,1\n1,-1" + ending);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(lines_of(run.out).size(), 3u);
  }
}

// Runs a shell command line; its exit status and what it wrote on stderr.
CliRun run_shell(const std::string& command) {
  const std::string err = scratch("shell_err");
  const int status = std::system(("bash -c '" + command + "' 2>" + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, "", read_file(err)};
}

TEST(Cli, AnOutputThatCannotBeWrittenIsAnErrorNotASuccess) {
  const std::string cli = ACCEL_CLI_PATH;
  const std::string line = R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1})";
  std::string lines;
  for (int i = 0; i < 20'000; ++i) lines += line + "\n";
  std::ofstream(scratch("lines")) << lines;
  std::ofstream(scratch("csv")) << "v,a_des\n1,1\n";
  for (const std::string& args :
       std::vector<std::string>{"--batch <" + scratch("lines"), "--example", "--json", "",
                                "--certified", "--trajectory " + scratch("csv")}) {
    const CliRun full = run_shell(cli + " " + args + " >/dev/full");
    EXPECT_EQ(full.status, 1) << args;
    EXPECT_EQ(full.err, "accel-bounds: cannot write the output: No space left on device\n") << args;
  }
  // With SIGPIPE ignored a closed pipe is a write error, which stops the
  // batch at once: PIPESTATUS[0] is the CLI's own status.
  const CliRun closed = run_shell("trap \"\" PIPE; " + cli + " --batch <" + scratch("lines") +
                                  " | head -c 1 >/dev/null; exit ${PIPESTATUS[0]}");
  EXPECT_EQ(closed.status, 1);
  EXPECT_EQ(closed.err, "accel-bounds: cannot write the output: Broken pipe\n");
}

// The CLI with a pipe on each side, as a program that talks to it line by line.
class Conversation {
 public:
  Conversation() {
    int to_child[2];
    int from_child[2];
    EXPECT_EQ(pipe(to_child), 0);
    EXPECT_EQ(pipe(from_child), 0);
    pid_ = fork();
    if (pid_ == 0) {
      dup2(to_child[0], 0);
      dup2(from_child[1], 1);
      for (const int fd : {to_child[0], to_child[1], from_child[0], from_child[1]}) close(fd);
      execl(ACCEL_CLI_PATH, ACCEL_CLI_PATH, "--batch", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(to_child[0]);
    close(from_child[1]);
    in_ = to_child[1];
    out_ = from_child[0];
  }
  ~Conversation() {
    if (in_ >= 0) close(in_);
    close(out_);
    if (pid_ > 0) waitpid(pid_, nullptr, 0);
  }

  void say(const std::string& line) {
    const std::string text = line + "\n";
    EXPECT_EQ(write(in_, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  }
  // The next line of output, or "" if none comes within 20 s.
  std::string hear() {
    while (buffer_.find('\n') == std::string::npos) {
      pollfd ready{out_, POLLIN, 0};
      if (poll(&ready, 1, 20'000) <= 0) return "";
      char chunk[4096];
      const ssize_t got = read(out_, chunk, sizeof chunk);
      if (got <= 0) return "";
      buffer_.append(chunk, static_cast<std::size_t>(got));
    }
    const std::string line = buffer_.substr(0, buffer_.find('\n'));
    buffer_.erase(0, line.size() + 1);
    return line;
  }
  int finish() {
    close(in_);
    in_ = -1;
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  int in_ = -1;
  int out_ = -1;
  std::string buffer_;
};

TEST(Cli, BatchAnswersEachLineBeforeTheNextArrives) {
  Conversation cli;
  cli.say(R"({"jHat":1,"bHat":0.2,"rJ":0.2,"rB":0.1,"dMax":0.2,"v":1,"aDes":1})");
  EXPECT_EQ(cli.hear(),
            R"({"torque":1.2,"numerator":[0.7,1.3],"acceleration":[0.5833333333333334,1.625],)"
            R"("worstError":0.625})");
  cli.say(R"({"jHat":1})");
  EXPECT_EQ(cli.hear(), R"({"error":"missing parameter bHat","keys":["bHat"]})");
  EXPECT_EQ(cli.finish(), 0);
}

}  // namespace
}  // namespace accel
