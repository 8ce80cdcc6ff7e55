// Random models from the box, to show the band from inside: however many are
// drawn, their accelerations lie within it, and only the box's corners reach
// its ends. Samples illustrate; they never bound anything (a finite set of
// passing cases cannot prove containment).
//
// The generator is SplitMix64 (Steele, Lea and Flood, "Fast splittable
// pseudorandom number generators", OOPSLA 2014): a 64-bit state advanced by
// the golden-ratio increment 0x9E3779B97F4A7C15, each output the state mixed
// by two xor-shift-multiply rounds (constants 0xBF58476D1CE4E5B9 and
// 0x94D049BB133111EB) and a final xor-shift. A unit draw is the top 53 bits
// times 2^-53, in [0, 1). Only integer and IEEE arithmetic is used (no libm),
// so the native and WebAssembly builds draw the same models bit for bit.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "accel/bounds.hpp"
#include "accel/result.hpp"

namespace accel {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  // The top 53 bits as a double in [0, 1).
  double unit();

 private:
  std::uint64_t state_;
};

// uniform: each of J, B, d uniform in its range, independently.
// corners: each of J, B, d at one end of its range, with probability 1/2 each:
//   only the box's eight corners.
// normal: each a normal around the middle of its range (the nominal Jhat, Bhat
//   and d = 0 of the lesson's box) with the half-width as 2 sigma, truncated
//   to the range by rejection.
enum class SampleDistribution { uniform, corners, normal };

inline constexpr int kMaxSamples = 10'000;
// The largest seed a JS number holds exactly.
inline constexpr double kMaxSampleSeed = 9007199254740991.0;  // 2^53 - 1

struct SampleSpec {
  int count;
  std::uint64_t seed;
  SampleDistribution distribution;
};

// The spec from what a caller typed: count an integer from 0 to kMaxSamples,
// seed an integer from 0 to 2^53 - 1, distribution "uniform", "corners" or
// "normal". Errors carry the keys samples, sampleSeed and sampleDist.
Result<SampleSpec> sample_spec(double count, double seed, std::string_view distribution);
std::string_view distribution_name(SampleDistribution distribution);

// The models, one index per model. Model i is drawn from the generator's
// stream after models 0..i-1, so a larger count keeps the first models: a
// sample grows without changing the ones already drawn.
// B is drawn as its mismatch Bhat - B over the family's damping_mismatch
// (the bound's own W), so that a model is evaluated exactly as the band's
// ends are; damping holds Bhat - W.
struct ModelSamples {
  std::vector<double> inertia;
  std::vector<double> damping;
  std::vector<double> disturbance;
  std::vector<double> damping_mismatch;
};

// The family must be validated (family_from_half_widths, resolve_family, ...).
ModelSamples sample_models(const ModelFamily& family, const SampleSpec& spec);

// At each state s (velocity[s], a_des[s]), under the nominal command: every
// model's acceleration, acceleration[s * count + m]; the range the models
// reach; the band (as trajectory_bounds gives it); and how much of the band's
// width the models cover, in [0, 1] (1 where the band has no width). The
// models' accelerations are evaluated in the band's own order of operations,
// so rounding, being monotone, keeps every one inside the band and a corner
// model on its end bit for bit.
struct SampledAccelerations {
  std::vector<double> acceleration;
  std::vector<Interval> sampled;  // empty intervals (lo = +inf, hi = -inf) without models
  std::vector<Interval> band;
  std::vector<double> coverage;
};

Result<SampledAccelerations> sampled_accelerations(const ModelFamily& family,
                                                   const ModelSamples& models,
                                                   std::span<const double> velocity,
                                                   std::span<const double> a_des);

// The share of band's width that sampled spans: 1 for a band of no width.
double sample_coverage(Interval sampled, Interval band);

}  // namespace accel
