// Native throughput of the core's batch APIs (sweep_band, trajectory_bounds,
// certified_sweep_band) against a hand-written loop of the lesson's
// formula in its error form, compiled with the same flags. Before timing, main()
// checks that the core and the loops return the same doubles, so the figures
// compare the same work.
#include <benchmark/benchmark.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "accel/bounds.hpp"
#include "accel/certified.hpp"
#include "accel/parameters.hpp"
#include "accel/trajectory.hpp"

namespace accel {
namespace {

// The lesson's box at v = 1. Its kinks are at a_des = -0.3 and +0.3, outside
// the swept range, so the band holds exactly the evenly spaced points.
const ParameterSet kLesson = [] {
  ParameterSet p;
  p.j_hat = 1, p.b_hat = 0.2, p.r_j = 0.2, p.r_b = 0.1, p.d_max = 0.2, p.velocity = 1;
  return p;
}();
const ModelFamily kFamily = resolve_family(kLesson).value();
constexpr double kFrom = 0.5, kTo = 2.5;

// The deliberate second copy of the formula: the baseline, written as one
// would from the lesson, with all four quotients, and no validation. N =
// Jhat a_des + (Bhat - B) v + d, its error form, at the B and d that make it
// least and greatest; the worst error is ((Jhat - J) a_des + (Bhat - B) v +
// d) / J at the J each extreme takes, by the sign of its N.
struct HandSample {
  double torque, a_min, a_max, worst_error;
};

HandSample hand_bound(const ModelFamily& f, double v, double a_des) {
  const double tau = f.j_hat * a_des + f.b_hat * v;
  const double w_lo = f.damping_mismatch.lo * v;
  const double w_hi = f.damping_mismatch.hi * v;
  const double r_min = std::min(w_lo, w_hi) + f.disturbance.lo;
  const double r_max = std::max(w_lo, w_hi) + f.disturbance.hi;
  const double n_min = f.j_hat * a_des + r_min;
  const double n_max = f.j_hat * a_des + r_max;
  const double q[4] = {n_min / f.inertia.lo, n_min / f.inertia.hi, n_max / f.inertia.lo,
                       n_max / f.inertia.hi};
  // Jhat - J as the family holds it: -rJ and rJ exactly.
  const double j_below = n_min >= 0 ? f.inertia.hi : f.inertia.lo;
  const double j_above = n_max >= 0 ? f.inertia.lo : f.inertia.hi;
  const double below = (n_min >= 0 ? f.inertia_mismatch.lo : f.inertia_mismatch.hi) * a_des + r_min;
  const double above = (n_max >= 0 ? f.inertia_mismatch.hi : f.inertia_mismatch.lo) * a_des + r_max;
  return {tau, std::min({q[0], q[1], q[2], q[3]}), std::max({q[0], q[1], q[2], q[3]}),
          std::max(std::abs(below / j_below), std::abs(above / j_above))};
}

struct HandBand {
  std::vector<double> a_des, a_min, a_max;
};

HandBand hand_sweep(const ModelFamily& f, double v, int points) {
  HandBand band{std::vector<double>(points), std::vector<double>(points),
                std::vector<double>(points)};
  // The core's requests (request_grid.hpp): for these ends the numerator is
  // exact, so one division rounds the request correctly.
  for (int i = 0; i < points; ++i) {
    band.a_des[i] = (kFrom * (points - 1 - i) + kTo * i) / (points - 1);
    const HandSample sample = hand_bound(f, v, band.a_des[i]);
    band.a_min[i] = sample.a_min;
    band.a_max[i] = sample.a_max;
  }
  return band;
}

struct HandTrajectory {
  std::vector<double> torque, a_min, a_max, worst_error;
};

HandTrajectory hand_trajectory(const ModelFamily& f, const std::vector<double>& v,
                               const std::vector<double>& a_des) {
  const std::size_t n = v.size();
  HandTrajectory out{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
                     std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    const HandSample sample = hand_bound(f, v[i], a_des[i]);
    out.torque[i] = sample.torque;
    out.a_min[i] = sample.a_min;
    out.a_max[i] = sample.a_max;
    out.worst_error[i] = sample.worst_error;
  }
  return out;
}

// A smooth trajectory, five periods of v = 2 sin(w t) with its acceleration,
// so the numerators change sign as often as a real motion's would.
struct Samples {
  std::vector<double> v, a_des;
};

Samples trajectory_samples(std::size_t n) {
  Samples s{std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    const double phase = 10 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    s.v[i] = 2 * std::sin(phase);
    s.a_des[i] = 2 * std::cos(phase);
  }
  return s;
}

void per_sample(benchmark::State& state, std::size_t n) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void sweep_hand(benchmark::State& state) {
  const int points = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(hand_sweep(kFamily, 1, points));
  per_sample(state, points);
}

void sweep_core(benchmark::State& state) {
  const SweepRange range{kFrom, kTo, static_cast<int>(state.range(0))};
  for (auto _ : state) benchmark::DoNotOptimize(sweep_band(kFamily, 1, range));
  per_sample(state, range.points);
}

void sweep_certified(benchmark::State& state) {
  const SweepRange range{kFrom, kTo, static_cast<int>(state.range(0))};
  const auto parameters = IntervalParameterSet::points(kLesson);
  for (auto _ : state) benchmark::DoNotOptimize(certified_sweep_band(parameters, range));
  per_sample(state, range.points);
}

// One certified bound at the lesson's default request, with point inputs
// (the JS API's doubles) and with decimal inputs (the CLI's and the page's
// typed values, each the one-ulp interval around its decimal).
void bounds_certified(benchmark::State& state) {
  ParameterSet p = kLesson;
  p.a_des = 1;
  const auto parameters = IntervalParameterSet::points(p);
  for (auto _ : state) benchmark::DoNotOptimize(certified_bounds(parameters));
}

void bounds_certified_decimal(benchmark::State& state) {
  IntervalParameterSet parameters;
  for (const auto& [key, text] : {std::pair{"jHat", "1"},
                                  {"bHat", "0.2"},
                                  {"rJ", "0.2"},
                                  {"rB", "0.1"},
                                  {"dMax", "0.2"},
                                  {"v", "1"},
                                  {"aDes", "1"}}) {
    parameters.set_decimal(key, text);
  }
  for (auto _ : state) benchmark::DoNotOptimize(certified_bounds(parameters));
}

void trajectory_hand(benchmark::State& state) {
  const Samples s = trajectory_samples(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(hand_trajectory(kFamily, s.v, s.a_des));
  per_sample(state, s.v.size());
}

void trajectory_core(benchmark::State& state) {
  const Samples s = trajectory_samples(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(trajectory_bounds(kFamily, s.v, s.a_des));
  per_sample(state, s.v.size());
}

// 201 points is the page's sweep; 10^4 stays in cache; the trajectory scales to 10^6.
BENCHMARK(sweep_hand)->Arg(201)->Arg(10'000);
BENCHMARK(sweep_core)->Arg(201)->Arg(10'000);
BENCHMARK(sweep_certified)->Arg(201)->Arg(10'000);
BENCHMARK(bounds_certified);
BENCHMARK(bounds_certified_decimal);
BENCHMARK(trajectory_hand)->Arg(10'000)->Arg(100'000)->Arg(1'000'000);
BENCHMARK(trajectory_core)->Arg(10'000)->Arg(100'000)->Arg(1'000'000);

bool same(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}

bool core_matches_the_hand_loops() {
  const int points = 10'000;
  const HandBand hand = hand_sweep(kFamily, 1, points);
  const Band band = sweep_band(kFamily, 1, {kFrom, kTo, points}).value();
  const Samples s = trajectory_samples(points);
  const HandTrajectory hand_t = hand_trajectory(kFamily, s.v, s.a_des);
  const TrajectoryBounds core_t = trajectory_bounds(kFamily, s.v, s.a_des).value();
  return same(hand.a_des, band.a_des) && same(hand.a_min, band.a_min) &&
         same(hand.a_max, band.a_max) && same(hand_t.torque, core_t.torque) &&
         same(hand_t.a_min, core_t.a_min) && same(hand_t.a_max, core_t.a_max) &&
         same(hand_t.worst_error, core_t.worst_error);
}

// Microseconds for the kernel to hand out one fresh page. bench/run.sh keeps
// glibc from returning freed arrays to the kernel, so that the figures time
// the bound rather than this cost (on this VM, tens of times bare metal's).
double fresh_page_microseconds() {
  constexpr std::size_t kBytes = 64 << 20, kPage = 4096;
  const auto start = std::chrono::steady_clock::now();
  void* memory = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) return 0;
  for (std::size_t at = 0; at < kBytes; at += kPage) static_cast<volatile char*>(memory)[at] = 1;
  const std::chrono::duration<double, std::micro> elapsed =
      std::chrono::steady_clock::now() - start;
  munmap(memory, kBytes);
  return elapsed.count() / (kBytes / kPage);
}

}  // namespace
}  // namespace accel

int main(int argc, char** argv) {
  if (!accel::core_matches_the_hand_loops()) {
    std::fputs("core_bench: the core and the hand-written loops disagree\n", stderr);
    return 1;
  }
  benchmark::AddCustomContext("fresh_page_us", std::to_string(accel::fresh_page_microseconds()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
