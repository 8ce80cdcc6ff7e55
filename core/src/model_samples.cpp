#include "accel/model_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "accel/number_text.hpp"
#include "accel/trajectory.hpp"

namespace accel {

std::uint64_t SplitMix64::next() {
  state_ += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double SplitMix64::unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

namespace {

constexpr std::string_view kDistributionNames[] = {"uniform", "corners", "normal"};

// exp(x) for x in [-2, 0] by basic operations only (libm's exp may differ
// between the native and WebAssembly builds by an ulp, which would change
// which draws are accepted): a degree-10 Taylor polynomial at x/16, where it
// errs by under 1e-17, squared four times.
double exp_on_acceptance_range(double x) {
  // 1/k, rounded once at compile time, spares ten divisions a draw.
  constexpr auto kInverse = [] {
    std::array<double, 11> inverse{};
    for (int k = 1; k <= 10; ++k) inverse[k] = 1.0 / k;
    return inverse;
  }();
  const double t = x / 16;
  double sum = 1;
  for (int k = 10; k >= 1; --k) sum = 1 + sum * t * kInverse[k];
  for (int i = 0; i < 4; ++i) sum *= sum;
  return sum;
}

// z from the standard normal truncated to [-2, 2]: uniform proposals on
// [-2, 2], each accepted with probability exp(-z^2 / 2) (about 60 % are).
double truncated_normal(SplitMix64& random) {
  for (;;) {
    const double z = 4 * random.unit() - 2;
    if (random.unit() < exp_on_acceptance_range(-z * z / 2)) return z;
  }
}

// lo + t (hi - lo) for t in [0, 1] can round past hi by an ulp; a model
// outside the box would break the picture's one promise.
double within(Interval range, double x) { return std::min(range.hi, std::max(range.lo, x)); }

double draw(SplitMix64& random, Interval range, SampleDistribution distribution) {
  switch (distribution) {
    case SampleDistribution::uniform:
      return within(range, range.lo + random.unit() * (range.hi - range.lo));
    case SampleDistribution::corners:
      return (random.next() >> 63) != 0 ? range.hi : range.lo;
    case SampleDistribution::normal: {
      const double middle = range.lo / 2 + range.hi / 2;
      const double half_width = range.hi / 2 - range.lo / 2;
      return within(range, middle + truncated_normal(random) * (half_width / 2));
    }
  }
  return range.lo;
}

// The models' accelerations at one state; the same operations, in the same
// order, as nominal_numerator_range and acceleration_range:
// (Jhat a_des + (W v + d)) / J.
void accelerations_at(const ModelSamples& models, double t0, double velocity,
                      double* __restrict out) {
  const std::size_t n = models.inertia.size();
  const double* __restrict j = models.inertia.data();
  const double* __restrict w = models.damping_mismatch.data();
  const double* __restrict d = models.disturbance.data();
  for (std::size_t m = 0; m < n; ++m) out[m] = (t0 + (w[m] * velocity + d[m])) / j[m];
}

Interval range_of(const double* values, std::size_t n) {
  Interval range{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t m = 0; m < n; ++m) {
    range.lo = std::min(range.lo, values[m]);
    range.hi = std::max(range.hi, values[m]);
  }
  return range;
}

}  // namespace

std::string_view distribution_name(SampleDistribution distribution) {
  return kDistributionNames[static_cast<int>(distribution)];
}

Result<SampleSpec> sample_spec(double count, double seed, std::string_view distribution) {
  if (!(count >= 0 && count <= kMaxSamples && std::trunc(count) == count)) {
    return InputError{"samples must be an integer from 0 to " + std::to_string(kMaxSamples) +
                          ", got " + shortest_text(count),
                      {"samples"}};
  }
  if (!(seed >= 0 && seed <= kMaxSampleSeed && std::trunc(seed) == seed)) {
    return InputError{
        "sampleSeed must be an integer from 0 to 9007199254740991, got " + shortest_text(seed),
        {"sampleSeed"}};
  }
  const auto* name =
      std::find(std::begin(kDistributionNames), std::end(kDistributionNames), distribution);
  if (name == std::end(kDistributionNames)) {
    std::string shown(distribution.substr(0, 40));
    return InputError{"sampleDist must be uniform, corners or normal, got \"" + shown + "\"",
                      {"sampleDist"}};
  }
  return SampleSpec{static_cast<int>(count), static_cast<std::uint64_t>(seed),
                    static_cast<SampleDistribution>(name - std::begin(kDistributionNames))};
}

ModelSamples sample_models(const ModelFamily& family, const SampleSpec& spec) {
  SplitMix64 random(spec.seed);
  ModelSamples models;
  const auto n = static_cast<std::size_t>(spec.count);
  models.inertia.reserve(n);
  models.damping.reserve(n);
  models.disturbance.reserve(n);
  models.damping_mismatch.reserve(n);
  for (std::size_t m = 0; m < n; ++m) {
    models.inertia.push_back(draw(random, family.inertia, spec.distribution));
    const double w = draw(random, family.damping_mismatch, spec.distribution);
    models.damping_mismatch.push_back(w);
    // For a box given as ranges W's ends were rounded once, so Bhat - W may
    // step an ulp past B's; the model shown stays in the box.
    models.damping.push_back(within(family.damping, family.b_hat - w));
    models.disturbance.push_back(draw(random, family.disturbance, spec.distribution));
  }
  return models;
}

double sample_coverage(Interval sampled, Interval band) {
  if (!(sampled.lo <= sampled.hi)) return 0;
  const double width = band.hi - band.lo;
  if (width == 0) return 1;
  // sampled lies in band and subtraction rounds monotonically: at most 1.
  return (sampled.hi - sampled.lo) / width;
}

Result<SampledAccelerations> sampled_accelerations(const ModelFamily& family,
                                                   const ModelSamples& models,
                                                   std::span<const double> velocity,
                                                   std::span<const double> a_des) {
  const auto bounds = trajectory_bounds(family, velocity, a_des);
  if (!bounds.ok()) return bounds.input_error();
  const std::size_t states = velocity.size();
  const std::size_t n = models.inertia.size();
  SampledAccelerations out;
  out.acceleration.resize(states * n);
  out.sampled.reserve(states);
  out.band.reserve(states);
  out.coverage.reserve(states);
  for (std::size_t s = 0; s < states; ++s) {
    double* at = out.acceleration.data() + s * n;
    accelerations_at(models, family.j_hat * a_des[s], velocity[s], at);
    const Interval band{bounds.value().a_min[s], bounds.value().a_max[s]};
    out.sampled.push_back(range_of(at, n));
    out.band.push_back(band);
    out.coverage.push_back(sample_coverage(out.sampled.back(), band));
  }
  return out;
}

}  // namespace accel
