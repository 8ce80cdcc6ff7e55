// Sampled models: the generator's published first values, models inside the
// box, corners that are the box's eight corners, and sampled accelerations
// inside the band (plain bit for bit, certified as an enclosure) with their
// coverage of it.
#include "accel/model_samples.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>
#include <vector>

#include "accel/certified.hpp"
#include "accel/parameters.hpp"
#include "fixtures.hpp"

namespace accel {
namespace {

const ModelFamily kLesson = family_from_half_widths({1.0, 0.2, 0.2, 0.1, 0.2}).value();
// Ranges off the origin and of very different widths, as an explicit box.
const ModelFamily kRanges =
    family_from_ranges({1.0, 0.2, {0.05, 3.0}, {0.0, 1e-3}, {-5.0, 0.5}}).value();

constexpr SampleDistribution kDistributions[] = {
    SampleDistribution::uniform, SampleDistribution::corners, SampleDistribution::normal};

ModelSamples draw(const ModelFamily& family, int count, std::uint64_t seed,
                  SampleDistribution distribution) {
  return sample_models(family, {count, seed, distribution});
}

// Requests and velocities on both sides of 0, with 0 itself.
struct States {
  std::vector<double> v, a_des;
};
States grid() {
  States states;
  for (int i = -4; i <= 4; ++i) {
    for (int k = -10; k <= 10; ++k) {
      states.v.push_back(0.5 * i);
      states.a_des.push_back(0.3 * k);
    }
  }
  return states;
}

TEST(SplitMix64, FirstValuesAreTheReferenceImplementations) {
  // Vigna's splitmix64.c from state 0.
  SplitMix64 random(0);
  EXPECT_EQ(random.next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(random.next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(random.next(), 0x06C45D188009454FULL);
  EXPECT_EQ(random.next(), 0xF88BB8A8724C81ECULL);
  SplitMix64 seeded(42);
  EXPECT_EQ(seeded.next(), 0xBDD732262FEB6E95ULL);
  // The top 53 bits of 0xE220A8397B1DCDAF, times 2^-53.
  EXPECT_EQ(SplitMix64(0).unit(), 0.8833108082136426);
}

// FNV-1a, 64 bits, over each double's little-endian bytes, as the fixture says.
std::uint64_t digest(const std::vector<const std::vector<double>*>& arrays) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const auto* values : arrays) {
    for (const double value : *values) {
      unsigned char bytes[sizeof value];
      std::memcpy(bytes, &value, sizeof value);
      for (const unsigned char byte : bytes) hash = (hash ^ byte) * 0x100000001b3ULL;
    }
  }
  return hash;
}

TEST(SampleModels, TheNativeCoreDrawsTheSharedFixturesModelsBitForBit) {
  std::ifstream in(testing::fixture_path("model_samples.json"));
  const auto fixture = nlohmann::json::parse(in);
  const std::vector<double> v = fixture["states"]["v"];
  const std::vector<double> a_des = fixture["states"]["aDes"];
  for (const auto& entry : fixture["cases"]) {
    SCOPED_TRACE(entry["params"].dump() + " " + entry["sampleDist"].get<std::string>());
    const auto family = resolve_family(testing::parameters_from(entry["params"]));
    const auto spec =
        sample_spec(entry["samples"], entry["sampleSeed"], entry["sampleDist"].get<std::string>());
    ASSERT_TRUE(family.ok() && spec.ok());
    const auto models = sample_models(family.value(), spec.value());
    for (std::size_t m = 0; m < 3; ++m) {
      EXPECT_EQ(models.inertia[m], entry["first"][m][0].get<double>());
      EXPECT_EQ(models.damping[m], entry["first"][m][1].get<double>());
      EXPECT_EQ(models.disturbance[m], entry["first"][m][2].get<double>());
    }
    const auto sampled = sampled_accelerations(family.value(), models, v, a_des).value();
    for (std::size_t s = 0; s < v.size(); ++s) {
      EXPECT_EQ(sampled.sampled[s].lo, entry["sampledLo"][s].get<double>());
      EXPECT_EQ(sampled.sampled[s].hi, entry["sampledHi"][s].get<double>());
      EXPECT_EQ(sampled.coverage[s], entry["coverage"][s].get<double>());
    }
    const auto hash =
        digest({&models.inertia, &models.damping, &models.disturbance, &sampled.acceleration});
    EXPECT_EQ(hash, std::stoull(entry["digest"].get<std::string>(), nullptr, 16));
  }
}

TEST(SampleModels, EveryModelLiesInTheBox) {
  for (const ModelFamily& family : {kLesson, kRanges}) {
    for (const auto distribution : kDistributions) {
      const auto models = draw(family, kMaxSamples, 7, distribution);
      ASSERT_EQ(models.inertia.size(), static_cast<std::size_t>(kMaxSamples));
      for (int m = 0; m < kMaxSamples; ++m) {
        ASSERT_GE(models.inertia[m], family.inertia.lo);
        ASSERT_LE(models.inertia[m], family.inertia.hi);
        ASSERT_GE(models.damping[m], family.damping.lo);
        ASSERT_LE(models.damping[m], family.damping.hi);
        ASSERT_GE(models.disturbance[m], family.disturbance.lo);
        ASSERT_LE(models.disturbance[m], family.disturbance.hi);
      }
    }
  }
}

TEST(SampleModels, CornersAreExactlyTheEightCornersOfTheBox) {
  const auto models = draw(kLesson, 1000, 3, SampleDistribution::corners);
  std::set<std::tuple<double, double, double>> seen;
  for (std::size_t m = 0; m < models.inertia.size(); ++m) {
    seen.insert({models.inertia[m], models.damping[m], models.disturbance[m]});
  }
  std::set<std::tuple<double, double, double>> corners;
  for (const double j : {0.8, 1.2}) {
    for (const double b : {kLesson.damping.lo, kLesson.damping.hi}) {
      for (const double d : {-0.2, 0.2}) corners.insert({j, b, d});
    }
  }
  EXPECT_EQ(seen, corners);
}

TEST(SampleModels, AGrowingSampleKeepsItsFirstModels) {
  for (const auto distribution : kDistributions) {
    const auto first = draw(kLesson, 100, 11, distribution);
    const auto grown = draw(kLesson, 200, 11, distribution);
    for (std::size_t m = 0; m < 100; ++m) {
      ASSERT_EQ(first.inertia[m], grown.inertia[m]);
      ASSERT_EQ(first.damping[m], grown.damping[m]);
      ASSERT_EQ(first.disturbance[m], grown.disturbance[m]);
    }
    const auto other = draw(kLesson, 100, 12, distribution);
    EXPECT_NE(first.inertia, other.inertia);
  }
}

double mean(const std::vector<double>& x) {
  double sum = 0;
  for (const double value : x) sum += value;
  return sum / static_cast<double>(x.size());
}
double deviation(const std::vector<double>& x) {
  const double mu = mean(x);
  double sum = 0;
  for (const double value : x) sum += (value - mu) * (value - mu);
  return std::sqrt(sum / static_cast<double>(x.size() - 1));
}

TEST(SampleModels, DistributionsHaveTheirMeansAndSpreads) {
  // J in [0.8, 1.2]: uniform has sigma 0.4/sqrt(12); the normal with sigma
  // r_J/2 = 0.1 truncated at 2 sigma has 0.1 sqrt(1 - 4 phi(2)/(2 Phi(2) - 1))
  // = 0.087963; standard errors at 10^4 samples are under 0.001.
  const auto uniform = draw(kLesson, kMaxSamples, 1, SampleDistribution::uniform);
  EXPECT_NEAR(mean(uniform.inertia), 1.0, 0.004);
  EXPECT_NEAR(deviation(uniform.inertia), 0.4 / std::sqrt(12.0), 0.003);
  const auto normal = draw(kLesson, kMaxSamples, 1, SampleDistribution::normal);
  EXPECT_NEAR(mean(normal.inertia), 1.0, 0.003);
  EXPECT_NEAR(deviation(normal.inertia), 0.087963, 0.003);
  EXPECT_NEAR(mean(normal.disturbance), 0.0, 0.003);
  EXPECT_NEAR(deviation(normal.disturbance), 0.087963, 0.003);
}

TEST(SampledAccelerations, LieInsideThePlainBandAndCornersReachItsEnds) {
  const States states = grid();
  for (const ModelFamily& family : {kLesson, kRanges}) {
    for (const auto distribution : kDistributions) {
      const auto models = draw(family, kMaxSamples, 5, distribution);
      const auto result = sampled_accelerations(family, models, states.v, states.a_des);
      ASSERT_TRUE(result.ok()) << result.error();
      const auto& sampled = result.value();
      for (std::size_t s = 0; s < states.v.size(); ++s) {
        const Interval band = sampled.band[s];
        for (int m = 0; m < kMaxSamples; ++m) {
          const double a = sampled.acceleration[s * kMaxSamples + m];
          ASSERT_GE(a, band.lo) << "state " << s << " model " << m;
          ASSERT_LE(a, band.hi) << "state " << s << " model " << m;
        }
        ASSERT_EQ(sampled.coverage[s], sample_coverage(sampled.sampled[s], band));
        if (distribution == SampleDistribution::corners) {
          // A corner model is evaluated as the band's end is: the same double.
          ASSERT_EQ(sampled.sampled[s].lo, band.lo);
          ASSERT_EQ(sampled.sampled[s].hi, band.hi);
          ASSERT_EQ(sampled.coverage[s], 1.0);
        } else if (band.hi > band.lo) {
          ASSERT_LT(sampled.coverage[s], 1.0) << "state " << s;
        }
      }
    }
  }
}

// Corner models sit on the plain band's ends, which are rounded to the
// nearest and may lie an ulp beyond the certified enclosure of the exact ends;
// models drawn inside the box stay within it.
TEST(SampledAccelerations, InteriorModelsLieInsideTheCertifiedBand) {
  const States states = grid();
  for (const auto distribution : {SampleDistribution::uniform, SampleDistribution::normal}) {
    const auto models = draw(kLesson, kMaxSamples, 9, distribution);
    const auto result = sampled_accelerations(kLesson, models, states.v, states.a_des);
    ASSERT_TRUE(result.ok());
    for (std::size_t s = 0; s < states.v.size(); ++s) {
      ParameterSet parameters;
      parameters.j_hat = 1.0;
      parameters.b_hat = 0.2;
      parameters.r_j = 0.2;
      parameters.r_b = 0.1;
      parameters.d_max = 0.2;
      parameters.velocity = states.v[s];
      parameters.a_des = states.a_des[s];
      const auto certified = certified_bounds(IntervalParameterSet::points(parameters));
      ASSERT_TRUE(certified.ok()) << certified.error();
      const Interval enclosure = certified.value().acceleration;
      ASSERT_LE(enclosure.lo, result.value().sampled[s].lo) << "state " << s;
      ASSERT_GE(enclosure.hi, result.value().sampled[s].hi) << "state " << s;
    }
  }
}

TEST(SampledAccelerations, TheLessonsRequestIsCoveredOnlyInPart) {
  // At v = 1, a_des = 1 the band is [0.7/1.2, 1.3/0.8]; uniform samples stop short of both ends.
  const std::vector<double> v{1.0}, a_des{1.0};
  const auto uniform = sampled_accelerations(
      kLesson, draw(kLesson, kMaxSamples, 0, SampleDistribution::uniform), v, a_des);
  ASSERT_TRUE(uniform.ok());
  EXPECT_EQ(uniform.value().band[0].lo, 0.7 / 1.2);
  EXPECT_EQ(uniform.value().band[0].hi, 1.625);
  EXPECT_GT(uniform.value().sampled[0].lo, 0.7 / 1.2);
  EXPECT_LT(uniform.value().sampled[0].hi, 1.625);
  EXPECT_GT(uniform.value().coverage[0], 0.8);
  EXPECT_LT(uniform.value().coverage[0], 1.0);
  const auto normal = sampled_accelerations(
      kLesson, draw(kLesson, kMaxSamples, 0, SampleDistribution::normal), v, a_des);
  EXPECT_LT(normal.value().coverage[0], uniform.value().coverage[0]);
}

TEST(SampleCoverage, IsTheShareOfTheBandsWidth) {
  EXPECT_EQ(sample_coverage({1.0, 2.0}, {0.0, 4.0}), 0.25);
  EXPECT_EQ(sample_coverage({0.5, 1.5}, {0.5, 1.5}), 1.0);
  // A band of no width is covered whole by any sample of it, and by none without one.
  EXPECT_EQ(sample_coverage({0.0, 0.0}, {0.0, 0.0}), 1.0);
  const auto none = sampled_accelerations(kLesson, draw(kLesson, 0, 0, SampleDistribution::uniform),
                                          std::vector<double>{1.0}, std::vector<double>{1.0});
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none.value().coverage[0], 0.0);
  EXPECT_TRUE(none.value().acceleration.empty());
}

TEST(SampleSpec, RulesNameTheParameterAndTheValue) {
  const auto spec = sample_spec(10000, 9007199254740991.0, "normal");
  ASSERT_TRUE(spec.ok());
  EXPECT_EQ(spec.value().seed, 9007199254740991ULL);
  EXPECT_EQ(spec.value().distribution, SampleDistribution::normal);
  EXPECT_EQ(sample_spec(10001, 0, "uniform").error(),
            "samples must be an integer from 0 to 10000, got 10001");
  EXPECT_EQ(sample_spec(1.5, 0, "uniform").input_error().keys, std::vector<std::string>{"samples"});
  EXPECT_EQ(sample_spec(std::nan(""), 0, "uniform").error(),
            "samples must be an integer from 0 to 10000, got nan");
  EXPECT_EQ(sample_spec(5, -1, "uniform").error(),
            "sampleSeed must be an integer from 0 to 9007199254740991, got -1");
  EXPECT_EQ(sample_spec(5, 0, "gauss").error(),
            "sampleDist must be uniform, corners or normal, got \"gauss\"");
  EXPECT_EQ(sample_spec(5, 0, "gauss").input_error().keys, std::vector<std::string>{"sampleDist"});
}

TEST(SampledAccelerations, AStateWithoutABandIsNamed) {
  const auto models = draw(kLesson, 10, 0, SampleDistribution::uniform);
  const auto result = sampled_accelerations(kLesson, models, std::vector<double>{1.0, NAN},
                                            std::vector<double>{1.0, 1.0});
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error(), "sample 1: v must be a number, got nan");
}

}  // namespace
}  // namespace accel
