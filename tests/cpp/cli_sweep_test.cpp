// accel-bounds --sweep: the band over a_des or over v as CSV, each row the
// core's sweep bit for bit (shortest round-trip text), plain and certified,
// and errors that name the flag.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "accel/number_text.hpp"
#include "accel/parameters.hpp"
#include "accel/velocity_sweep.hpp"
#include "cli_run.hpp"

namespace accel {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

ParameterSet lesson() {
  ParameterSet p;
  p.j_hat = 1.0;
  p.b_hat = 0.2;
  p.r_j = 0.2;
  p.r_b = 0.1;
  p.d_max = 0.2;
  p.velocity = 1.0;
  p.a_des = 1.0;
  return p;
}

TEST(CliSweep, OverVelocityIsTheCoresBandWithItsKinks) {
  const auto run = testing::run_cli("--sweep v --sweep-from -10 --sweep-to 10 --sweep-points 5");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto lines = lines_of(run.out);
  const ModelFamily family = resolve_family(lesson()).value();
  const auto band = sweep_velocity_band(family, 1.0, {-10, 10, 5}).value();
  ASSERT_EQ(lines.size(), band.v.size() + 1);
  EXPECT_EQ(lines[0], "v,a_min,a_max");
  for (std::size_t i = 0; i < band.v.size(); ++i) {
    EXPECT_EQ(lines[i + 1], shortest_text(band.v[i]) + "," + shortest_text(band.a_min[i]) + "," +
                                shortest_text(band.a_max[i]));
  }
  // The kinks at -8 and 8 (N_min = 0) lie between the grid's points -10, -5, 0, 5, 10.
  EXPECT_EQ(band.v.size(), 7u);
}

TEST(CliSweep, OverTheRequestIsTheLessonsBand) {
  const auto run = testing::run_cli("--sweep aDes --sweep-points 5");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto lines = lines_of(run.out);
  EXPECT_EQ(lines[0], "a_des,a_min,a_max");
  // a_des = 1 at v = 1: [0.583333, 1.625000], the kinks at -0.3 and 0.3 added.
  EXPECT_EQ(lines.size(), 8u);
  EXPECT_EQ(lines[6], "1,0.5833333333333334,1.625");
}

TEST(CliSweep, CertifiedEndsEncloseThePlainOnes) {
  const auto plain = lines_of(testing::run_cli("--sweep v --r-j 0 --d-max 0 --sweep-points 3").out);
  const auto certified =
      lines_of(testing::run_cli("--certified --sweep v --r-j 0 --d-max 0 --sweep-points 3").out);
  ASSERT_EQ(plain.size(), certified.size());
  EXPECT_EQ(plain[2], "0,1,1");
  EXPECT_EQ(certified[2], "0,1,1");
}

TEST(CliSweep, ErrorsNameTheFlagOrTheRule) {
  EXPECT_EQ(testing::run_cli("--sweep w").err,
            "accel-bounds: --sweep expects aDes or v, got 'w'\n(see accel-bounds --help)\n");
  EXPECT_EQ(testing::run_cli("--sweep v --sweep-from 2 --sweep-to -2").err,
            "accel-bounds: v to must be > v from = 2, got -2\n(see accel-bounds --help)\n");
  EXPECT_EQ(testing::run_cli("--sweep v --sweep-points x").status, 2);
  EXPECT_EQ(testing::run_cli("--sweep v --json").status, 2);
}

}  // namespace
}  // namespace accel
