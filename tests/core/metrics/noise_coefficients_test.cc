#include "core/metrics/noise_coefficients.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "core/metrics/allan.h"
#include "gtest/gtest.h"
#include "tests/testutil/noise_synth.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::AddFlicker;
using ::gyrocomp::testing::AddIntegratedFlicker;
using ::gyrocomp::testing::AddRamp;
using ::gyrocomp::testing::AddRandomWalk;
using ::gyrocomp::testing::AddWhite;
using ::gyrocomp::testing::FlickerExpectedAvar;
using ::gyrocomp::testing::IntegratedFlickerExpectedAvar;

NoiseCoefficients Fit(const std::vector<double>& y, double tau0_s) {
  return FitNoiseCoefficients(OverlappingAllanCurve(y, tau0_s));
}

double RelativeError(double value, double truth) { return std::fabs(value / truth - 1.0); }

// White rate noise of σ per sample at f_s = 1/τ0: N = σ/√f_s.
TEST(NoiseCoefficientsTest, WhiteNoiseGivesAngleRandomWalk) {
  const double tau0_s = 0.01;  // 100 Hz
  const double sigma_hz = 0.05;
  std::mt19937_64 rng(21);
  std::vector<double> y(1 << 17, 0.0);
  AddWhite(sigma_hz, rng, &y);
  const NoiseCoefficients c = Fit(y, tau0_s);
  const double truth = sigma_hz * std::sqrt(tau0_s);
  ASSERT_TRUE(c.angle_random_walk.identified);
  EXPECT_LT(RelativeError(c.angle_random_walk.value, truth), 0.05);
  EXPECT_LT(c.angle_random_walk.relative_uncertainty, 0.01);
  EXPECT_DOUBLE_EQ(c.angle_random_walk.tau_min_s, tau0_s);
  EXPECT_GT(c.angle_random_walk.tau_max_s, 100.0);
  EXPECT_FALSE(c.bias_instability.identified);
  EXPECT_FALSE(c.rate_random_walk.identified);
  EXPECT_FALSE(c.rate_ramp.identified);
}

// A rate random walk of step s per sample: K = s/√τ0 (the discrete walk's
// extra white part s²τ0/6 goes to N).
TEST(NoiseCoefficientsTest, RandomWalkGivesRateRandomWalk) {
  const double tau0_s = 0.1;
  const double step_hz = 1e-4;
  std::mt19937_64 rng(22);
  std::vector<double> y(1 << 18, 0.0);
  AddRandomWalk(step_hz, rng, &y);
  AddWhite(1e-4, rng, &y);
  const NoiseCoefficients c = Fit(y, tau0_s);
  const double truth = step_hz / std::sqrt(tau0_s);
  ASSERT_TRUE(c.rate_random_walk.identified);
  EXPECT_LT(RelativeError(c.rate_random_walk.value, truth), 0.05);
  EXPECT_FALSE(c.bias_instability.identified);
}

// The synthesised flicker's exact expected AVAR sits on the IEEE 952 floor
// 2 ln 2 h = (0.664 B)² with B = √(π h), away from the first few taus and
// the record length.
TEST(NoiseCoefficientsTest, FlickerSynthesisHasTheIeeeFloor) {
  const double b_hz = 0.01;
  const double h = b_hz * b_hz / std::numbers::pi;
  const double floor = kFlickerFloorFactor * kFlickerFloorFactor * b_hz * b_hz;
  EXPECT_NEAR(2.0 * std::numbers::ln2 * h, floor, 1e-12 * floor);
  const std::size_t n = 1 << 16;
  for (int m = 16; m <= static_cast<int>(n / 64); m *= 2) {
    EXPECT_NEAR(FlickerExpectedAvar(h, n, m) / floor, 1.0, 0.01) << "m " << m;
  }
  // The first points of sampled flicker lie above the floor.
  EXPECT_GT(FlickerExpectedAvar(h, n, 1) / floor, 1.15);
}

// The integrating sensor's flicker is on the floor from m = 1 on, and so is
// what the fit's model assumes.
TEST(NoiseCoefficientsTest, IntegratedFlickerSynthesisIsOnTheFloorFromTheFirstPoint) {
  const double b_hz = 0.01;
  const double h = b_hz * b_hz / std::numbers::pi;
  const double floor = kFlickerFloorFactor * kFlickerFloorFactor * b_hz * b_hz;
  const std::size_t n = 1 << 16;
  for (int m = 1; m <= static_cast<int>(n / 64); m *= 2) {
    EXPECT_NEAR(IntegratedFlickerExpectedAvar(h, n, m) / floor, 1.0, 0.01) << "m " << m;
  }
}

// The fit of the noise-free expected curve (flicker B = 1 + white 0.3):
// exact on integrated flicker; on point-sampled flicker the excess of the
// first points is taken partly for white noise and B comes out 0.75 % low,
// whatever the record length. That bias, not the interval, is why B's
// coverage on AddFlicker falls at long records (docs/METRICS.md).
TEST(NoiseCoefficientsTest, PointSampledFlickerBiasesTheFitOfItsExpectedCurve) {
  for (int log2_samples : {12, 16}) {
    const std::size_t n = std::size_t{1} << log2_samples;
    std::vector<AllanPoint> point_sampled, integrated;
    for (int m : OctaveTauGrid(n)) {
      const std::int64_t terms = static_cast<std::int64_t>(n) - 2 * m + 1;
      const double white = 0.09 / m;
      const double h = 1.0 / std::numbers::pi;
      point_sampled.push_back({m, 1.0 * m, std::sqrt(FlickerExpectedAvar(h, n, m) + white), terms});
      integrated.push_back(
          {m, 1.0 * m, std::sqrt(IntegratedFlickerExpectedAvar(h, n, m) + white), terms});
    }
    EXPECT_NEAR(FitNoiseCoefficients(point_sampled).bias_instability.value, 0.9925, 0.0005)
        << log2_samples;
    EXPECT_NEAR(FitNoiseCoefficients(integrated).bias_instability.value, 1.0, 0.001)
        << log2_samples;
  }
}

TEST(NoiseCoefficientsTest, FlickerGivesBiasInstability) {
  const double b_hz = 0.01;
  std::mt19937_64 rng(23);
  std::vector<double> y(1 << 18, 0.0);
  AddFlicker(b_hz * b_hz / std::numbers::pi, rng, &y);
  AddWhite(0.002, rng, &y);
  const NoiseCoefficients c = Fit(y, 0.1);
  ASSERT_TRUE(c.bias_instability.identified);
  EXPECT_LT(RelativeError(c.bias_instability.value, b_hz), 0.10);
  EXPECT_FALSE(c.rate_random_walk.identified);
}

TEST(NoiseCoefficientsTest, LinearDriftGivesRateRamp) {
  const double tau0_s = 0.1;
  const double ramp_hz_per_s = 1e-4;
  std::mt19937_64 rng(24);
  std::vector<double> y(1 << 16, 0.0);
  AddRamp(ramp_hz_per_s, tau0_s, &y);
  AddWhite(0.01, rng, &y);
  const NoiseCoefficients c = Fit(y, tau0_s);
  ASSERT_TRUE(c.rate_ramp.identified);
  EXPECT_LT(RelativeError(c.rate_ramp.value, ramp_hz_per_s), 0.05);
  ASSERT_TRUE(c.angle_random_walk.identified);
  EXPECT_LT(RelativeError(c.angle_random_walk.value, 0.01 * std::sqrt(tau0_s)), 0.05);
  // Each term is read where it dominates: white first, the ramp later.
  EXPECT_LT(c.angle_random_walk.tau_max_s, c.rate_ramp.tau_min_s);
}

// White, flicker and random walk together, in separate tau ranges: each is
// read on its own range, in increasing tau.
TEST(NoiseCoefficientsTest, ThreeTermsAreSeparated) {
  const double tau0_s = 0.1;
  const double sigma_hz = 0.05, b_hz = 0.003, step_hz = 2e-5;
  std::mt19937_64 rng(25);
  std::vector<double> y(1 << 20, 0.0);
  AddWhite(sigma_hz, rng, &y);
  AddFlicker(b_hz * b_hz / std::numbers::pi, rng, &y);
  AddRandomWalk(step_hz, rng, &y);
  const NoiseCoefficients c = Fit(y, tau0_s);
  ASSERT_TRUE(c.angle_random_walk.identified);
  ASSERT_TRUE(c.bias_instability.identified);
  ASSERT_TRUE(c.rate_random_walk.identified);
  EXPECT_LT(RelativeError(c.angle_random_walk.value, sigma_hz * std::sqrt(tau0_s)), 0.05);
  EXPECT_LT(RelativeError(c.bias_instability.value, b_hz), 0.10);
  // K rests on the last octaves of the record: looser.
  EXPECT_LT(RelativeError(c.rate_random_walk.value, step_hz / std::sqrt(tau0_s)),
            3.0 * c.rate_random_walk.relative_uncertainty);
  EXPECT_LT(c.angle_random_walk.tau_max_s, c.bias_instability.tau_min_s);
  EXPECT_LT(c.bias_instability.tau_max_s, c.rate_random_walk.tau_min_s);
}

TEST(NoiseCoefficientsTest, ShortRecordIdentifiesOnlyWhiteNoise) {
  std::mt19937_64 rng(26);
  std::vector<double> y(64, 0.0);
  AddWhite(0.02, rng, &y);
  AddRandomWalk(1e-4, rng, &y);
  const NoiseCoefficients c = Fit(y, 1.0);
  EXPECT_TRUE(c.angle_random_walk.identified);
  EXPECT_FALSE(c.bias_instability.identified);
  EXPECT_FALSE(c.rate_random_walk.identified);
  EXPECT_FALSE(c.rate_ramp.identified);
  EXPECT_EQ(c.rate_ramp.relative_uncertainty, 0.0);
  EXPECT_EQ(c.rate_ramp.num_points, 0);
}

TEST(NoiseCoefficientsTest, NothingToFit) {
  const NoiseCoefficients empty = FitNoiseCoefficients({});
  EXPECT_FALSE(empty.angle_random_walk.identified);
  EXPECT_EQ(empty.angle_random_walk.value, 0.0);
  const std::vector<double> constant(100, 3.0);
  const NoiseCoefficients flat = Fit(constant, 1.0);
  EXPECT_FALSE(flat.angle_random_walk.identified);
  EXPECT_FALSE(flat.bias_instability.identified);
}

TEST(NoiseCoefficientsTest, IndependentClustersOfOneRecordAreNOverM) {
  AllanPoint p;
  p.averaging_factor = 8;
  p.num_terms = 1000 - 2 * 8 + 1;
  EXPECT_DOUBLE_EQ(IndependentClusters(p), 1000.0 / 8.0);
}

TEST(NoiseCoefficientsTest, ModelDeviationAddsTheTerms) {
  NoiseCoefficients c;
  c.angle_random_walk.value = 2.0;
  c.bias_instability.value = 0.5;
  c.rate_random_walk.value = 0.1;
  c.rate_ramp.value = 0.01;
  const double tau = 4.0;
  const double avar = 4.0 / tau + std::pow(kFlickerFloorFactor * 0.5, 2) + 0.01 * tau / 3.0 +
                      1e-4 * tau * tau / 2.0;
  EXPECT_NEAR(ModelAllanDeviation(c, tau), std::sqrt(avar), 1e-15);
}

// Over many seeds the 1σ intervals cover the truth at their rate, 68.3 %:
// with 200 seeds the binomial spread is ±3.3 %, so a correct interval lands
// in 0.58 .. 0.78 (±3 sd). The measured rates, and the record lengths
// where the estimate of B on point-sampled flicker is biased by more than
// its interval, are in docs/METRICS.md "Uncertainty".
enum class Series { kWhite, kFlicker, kIntegratedFlicker, kRandomWalk };

struct CoverageCase {
  Series series;
  int log2_samples = 12;  // record length 2^log2_samples
  // The estimate's own bias exceeds its interval (see below): the coverage
  // is known to fall short of 1σ.
  bool biased = false;
};

// Names the case in gtest's output (not the struct's bytes, padding included).
void PrintTo(const CoverageCase& c, std::ostream* os) {
  *os << "series " << static_cast<int>(c.series) << ", 2^" << c.log2_samples
      << (c.biased ? ", biased" : "");
}

class NoiseCoverageTest : public ::testing::TestWithParam<CoverageCase> {};

TEST_P(NoiseCoverageTest, IntervalsCoverTheTruth) {
  constexpr int kSeeds = 200;
  int identified = 0, covered = 0;
  // Of the relative errors and the intervals, for docs/METRICS.md.
  double error_sum = 0.0, error_squares = 0.0, uncertainty_sum = 0.0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    std::mt19937_64 rng(5000 + seed);
    std::vector<double> y(std::size_t{1} << GetParam().log2_samples, 0.0);
    double truth = 0.0;
    const NoiseTerm* term = nullptr;
    NoiseCoefficients c;
    switch (GetParam().series) {
      case Series::kWhite:
        AddWhite(1.0, rng, &y);
        truth = 1.0;
        c = Fit(y, 1.0);
        term = &c.angle_random_walk;
        break;
      case Series::kFlicker:
      case Series::kIntegratedFlicker:
        if (GetParam().series == Series::kFlicker) {
          AddFlicker(1.0 / std::numbers::pi, rng, &y);
        } else {
          AddIntegratedFlicker(1.0 / std::numbers::pi, rng, &y);
        }
        AddWhite(0.3, rng, &y);
        truth = 1.0;
        c = Fit(y, 1.0);
        term = &c.bias_instability;
        break;
      case Series::kRandomWalk:
        AddRandomWalk(0.01, rng, &y);
        AddWhite(0.03, rng, &y);
        truth = 0.01;
        c = Fit(y, 1.0);
        term = &c.rate_random_walk;
        break;
    }
    if (!term->identified) continue;
    ++identified;
    if (RelativeError(term->value, truth) <= term->relative_uncertainty) {
      ++covered;
    }
    const double error = term->value / truth - 1.0;
    error_sum += error;
    error_squares += error * error;
    uncertainty_sum += term->relative_uncertainty;
  }
  ASSERT_GT(identified, kSeeds * 9 / 10);
  const double rate = static_cast<double>(covered) / identified;
  const double mean_error = error_sum / identified;
  RecordProperty("coverage", std::to_string(rate));
  RecordProperty("mean_error", std::to_string(mean_error));
  RecordProperty("sd_error",
                 std::to_string(std::sqrt(error_squares / identified - mean_error * mean_error)));
  RecordProperty("mean_uncertainty", std::to_string(uncertainty_sum / identified));
  if (GetParam().biased) {
    EXPECT_LT(rate, 0.58);
    return;
  }
  EXPECT_GT(rate, 0.58);
  EXPECT_LT(rate, 0.78);
}

// "N", "B", "B_integrated", "K"; "_2e16" for a record of other than 2^12
// samples.
std::string CaseName(const ::testing::TestParamInfo<CoverageCase>& info) {
  std::string name;
  switch (info.param.series) {
    case Series::kWhite:
      name = "N";
      break;
    case Series::kFlicker:
      name = "B";
      break;
    case Series::kIntegratedFlicker:
      name = "B_integrated";
      break;
    case Series::kRandomWalk:
      name = "K";
      break;
  }
  if (info.param.log2_samples != 12) name += "_2e" + std::to_string(info.param.log2_samples);
  return name;
}

INSTANTIATE_TEST_SUITE_P(Terms, NoiseCoverageTest,
                         ::testing::Values(CoverageCase{Series::kWhite},
                                           CoverageCase{Series::kFlicker},
                                           CoverageCase{Series::kIntegratedFlicker},
                                           CoverageCase{Series::kRandomWalk}),
                         CaseName);
// The same on longer records, for docs/METRICS.md (a few minutes; run with
// --gtest_also_run_disabled_tests --gtest_filter='*LongRecords*'). On
// point-sampled flicker (AddFlicker) the fitted B is biased by -0.75 % at
// every length, the excess of its first Allan points being taken partly
// for white noise; at 2^16 samples that bias is larger than the interval.
INSTANTIATE_TEST_SUITE_P(DISABLED_LongRecords, NoiseCoverageTest,
                         ::testing::Values(CoverageCase{Series::kWhite, 14},
                                           CoverageCase{Series::kFlicker, 14},
                                           CoverageCase{Series::kIntegratedFlicker, 14},
                                           CoverageCase{Series::kRandomWalk, 14},
                                           CoverageCase{Series::kWhite, 16},
                                           CoverageCase{Series::kFlicker, 16, /*biased=*/true},
                                           CoverageCase{Series::kIntegratedFlicker, 16},
                                           CoverageCase{Series::kRandomWalk, 16}),
                         CaseName);

}  // namespace
}  // namespace gyrocomp
