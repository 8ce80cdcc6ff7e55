// Runs the accel-bounds CLI as a user does, input and output through files,
// for the CLI tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace accel::testing {

struct CliRun {
  int status;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Named after the running test, so that ctest -j runs them side by side.
inline std::string scratch(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string path = ::testing::TempDir();
  path.append("accel_cli_").append(test->test_suite_name()).append("_").append(test->name());
  return path.append("_").append(name);
}

inline CliRun run_cli(const std::string& args, const std::string& input = "") {
  const std::string in = scratch("in"), out = scratch("out"), err = scratch("err");
  std::ofstream(in, std::ios::binary) << input;
  const std::string command =
      std::string(ACCEL_CLI_PATH) + " " + args + " <" + in + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(out), read_file(err)};
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace accel::testing
