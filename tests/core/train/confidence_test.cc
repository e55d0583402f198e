// The confidence calibration: the drift-error estimate, the fitted scale,
// and the calibrated confidence of trained models on records they never saw.

#include "core/train/confidence.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/model/model_codec.h"
#include "core/train/confidence_level.h"
#include "core/train/fit.h"
#include "core/train/recipe.h"
#include "gtest/gtest.h"
#include "sim/simulator.h"

namespace gyrocomp {
namespace {

constexpr int kW = kConfidenceWindow;

std::vector<double> Ramp(int n, double slope) {
  std::vector<double> c(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) c[static_cast<std::size_t>(t)] = 5.0 + slope * t;
  return c;
}

TEST(ConfidenceTest, DriftErrorEstimateOfARampIsItsRiseSinceTheStartWindow) {
  // Window means of c = 5 + t are 5 + t - (w - 1) / 2; the first window's is
  // 5 + (w - 1) / 2, so e(t) = t - (w - 1), from t = 2w - 1 on.
  const std::vector<double> c = Ramp(2000, 1.0);
  const std::vector<double> e = DriftErrorEstimate(c);
  ASSERT_EQ(e.size(), c.size() - (2 * kW - 1));
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double t = static_cast<double>(k + 2 * kW - 1);
    ASSERT_NEAR(e[k], t - (kW - 1), 1e-9) << k;
  }
  EXPECT_TRUE(DriftErrorEstimate(Ramp(2 * kW - 1, 1.0)).empty());
  EXPECT_EQ(DriftErrorEstimate(Ramp(2 * kW, 1.0)).size(), 1u);
}

TEST(ConfidenceTest, ScaleIsTheOneSigmaQuantileOfErrorOverSpread) {
  // Trace A: |e| / s = 1 everywhere; trace B: 3 everywhere, with half as
  // many samples. 2/3 of the ratios are 1, so the 68.27 % quantile is 3.
  const int n_a = 2 * kW - 1 + 1000, n_b = 2 * kW - 1 + 500;
  const std::vector<double> c_a = Ramp(n_a, 1.0), c_b = Ramp(n_b, 3.0);
  std::vector<double> s_a(c_a.size()), s_b(c_b.size());
  for (std::size_t t = 0; t < s_a.size(); ++t) s_a[t] = std::abs(static_cast<double>(t) - (kW - 1));
  for (std::size_t t = 0; t < s_b.size(); ++t) s_b[t] = std::abs(static_cast<double>(t) - (kW - 1));
  const ConfidenceCalibration cal = CalibrateConfidence({{c_a, s_a}, {c_b, s_b}});
  EXPECT_EQ(cal.samples, 1500);
  EXPECT_NEAR(cal.scale, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(cal.coverage, 1.0);
  // Only trace A: every ratio is 1.
  const ConfidenceCalibration a = CalibrateConfidence({{c_a, s_a}});
  EXPECT_NEAR(a.scale, 1.0, 1e-9);
  // Coverage of an already scaled sigma: sigma = s covers A, not B.
  EXPECT_NEAR(ConfidenceCoverage({{c_a, s_a}, {c_b, s_b}}), 1000.0 / 1500.0, 1e-12);
}

// A trace whose ratios |e| / s after t = 2w - 1 are `ratios`: c is a unit
// ramp, so e(t) = t - (w - 1) > 0, and s = e / ratio.
struct Trace {
  std::vector<double> c, s;
  explicit Trace(const std::vector<double>& ratios)
      : c(Ramp(2 * kW - 1 + static_cast<int>(ratios.size()), 1.0)), s(c.size(), 1.0) {
    for (std::size_t k = 0; k < ratios.size(); ++k) {
      s[k + 2 * kW - 1] = static_cast<double>(k + kW) / ratios[k];
    }
  }
  HeldOutTrace held_out() const { return {c, s}; }
};

std::vector<double> Grid(int n, double step) {
  std::vector<double> v;
  for (int k = 1; k <= n; ++k) v.push_back(step * k);
  return v;
}

TEST(ConfidenceLevelTest, RecordsAlikeKeepTheTargetLevel) {
  const std::vector<double> a = Grid(1000, 0.001);
  EXPECT_DOUBLE_EQ(CrossValidatedLevel({a, a, a}, kOneSigmaCoverage, kMaxCalibrationLevel),
                   kOneSigmaCoverage);
  // One record, or none with ratios: nothing to cross-validate.
  EXPECT_DOUBLE_EQ(CrossValidatedLevel({a, {}}, kOneSigmaCoverage, kMaxCalibrationLevel),
                   kOneSigmaCoverage);
}

TEST(ConfidenceLevelTest, RecordsThatDifferRaiseTheLevelUntilTheLeftOutOneIsCovered) {
  // A: 0.001 ... 1, B: 0.002 ... 2 (1000 each). Left out, A is covered
  // by B's p-quantile 2p entirely (p >= 1/2), B by A's p-quantile p for
  // the share p / 2, so the mean coverage (1 + p / 2) / 2 reaches 0.6827
  // at p = 0.7308.
  const std::vector<double> a = Grid(1000, 0.001), b = Grid(1000, 0.002);
  EXPECT_NEAR(CrossValidatedLevel({a, b}, kOneSigmaCoverage, kMaxCalibrationLevel),
              2.0 * (2.0 * kOneSigmaCoverage - 1.0), 0.002);
  // Records too unlike for any level up to the cap: the cap.
  const std::vector<double> far = Grid(1000, 1000.0);
  EXPECT_DOUBLE_EQ(CrossValidatedLevel({a, far}, kOneSigmaCoverage, kMaxCalibrationLevel),
                   kMaxCalibrationLevel);
}

TEST(ConfidenceTest, ScaleIsTakenAtTheCrossValidatedLevel) {
  const std::vector<double> a = Grid(1000, 0.001), b = Grid(1000, 0.002);
  const ConfidenceCalibration cal = CalibrateConfidence({Trace(a).held_out(), Trace(b).held_out()});
  EXPECT_EQ(cal.samples, 2000);
  EXPECT_NEAR(cal.level, 2.0 * (2.0 * kOneSigmaCoverage - 1.0), 0.002);
  // The scale is the pooled quantile at that level, so it covers that
  // share of the held-out ratios (more than 68.27 %).
  std::vector<double> pooled = a;
  pooled.insert(pooled.end(), b.begin(), b.end());
  std::sort(pooled.begin(), pooled.end());
  const auto rank = static_cast<std::size_t>(std::ceil(cal.level * 2000.0) - 1.0);
  EXPECT_NEAR(cal.scale, pooled[rank], 1e-9);
  EXPECT_NEAR(cal.coverage, cal.level, 1.0 / 2000.0);
  EXPECT_GT(cal.coverage, kOneSigmaCoverage);
}

TEST(ConfidenceTest, TooFewHeldOutSamplesGiveNoConfidence) {
  const std::vector<double> c = Ramp(2 * kW - 1 + 100, 1.0);
  const std::vector<double> s(c.size(), 1.0);
  const ConfidenceCalibration cal = CalibrateConfidence({{c, s}});
  EXPECT_EQ(cal.samples, 100);
  EXPECT_EQ(cal.scale, 0.0);
}

std::vector<Record> Simulated(const std::string& serial, std::uint64_t seed, double duration_s,
                              sim::SimProfile profile = sim::SimProfile::kEasy) {
  sim::SimOptions o;
  o.duration_s = duration_s;
  o.profile = profile;
  std::vector<Record> out;
  for (sim::Scenario s :
       {sim::Scenario::kStartup, sim::Scenario::kModeHop, sim::Scenario::kCurrentStep}) {
    out.push_back(sim::Simulate(serial, s, seed, o).value().record);
  }
  return out;
}

// Trains the default recipe on seeds 401-402 of each serial (two 30-minute
// records of each scenario), checks its calibration on the held-out runs
// and that the scale survives the model file, and returns the mean share
// of the errors on fresh records (seeds 503-504) that its sigma covers.
double MeanFreshCoverage(const std::vector<std::string>& serials, sim::SimProfile profile) {
  double coverage_sum = 0.0;
  int gyros = 0;
  for (const std::string& serial : serials) {
    std::vector<Record> train;
    for (std::uint64_t seed : {401u, 402u}) {
      for (Record& r : Simulated(serial, seed, 1800.0, profile)) train.push_back(std::move(r));
    }
    const FitResult fit = Fit(serial, train, RecipeByName(DefaultRecipeName()).value()).value();
    if (!fit.model.has_confidence()) {
      ADD_FAILURE() << serial << ": no confidence";
      continue;
    }
    EXPECT_GT(fit.report.confidence_samples, 1000) << serial;
    // The cross-validated level: at least the target on the held-out runs.
    EXPECT_GE(fit.report.confidence_coverage, kOneSigmaCoverage) << serial;
    EXPECT_LE(fit.report.confidence_coverage, kMaxCalibrationLevel + 0.01) << serial;
    EXPECT_EQ(fit.model.confidence_scale, fit.report.confidence_scale);
    EXPECT_EQ(DecodeModel(EncodeModel(fit.model)).value().confidence_scale,
              fit.model.confidence_scale);
    std::vector<Record> fresh;
    for (std::uint64_t seed : {503u, 504u}) {
      for (Record& r : Simulated(serial, seed, 1800.0, profile)) fresh.push_back(std::move(r));
    }
    const double coverage = LiveConfidenceCoverage(fit.model, fresh);
    std::printf("%s (%s): scale %.3f, held-out coverage %.3f, fresh coverage %.3f\n",
                serial.c_str(), std::string(sim::SimProfileName(profile)).c_str(),
                fit.model.confidence_scale, fit.report.confidence_coverage, coverage);
    coverage_sum += coverage;
    ++gyros;
  }
  return gyros > 0 ? coverage_sum / gyros : 0.0;
}

std::vector<std::string> Serials(int first, int count) {
  std::vector<std::string> out;
  for (int k = 0; k < count; ++k) out.push_back("DILAG-" + std::to_string(first + k));
  return out;
}

// The default recipe's ensemble gets a confidence calibrated on its
// leave-one-record-out runs through the live path; on fresh records of the
// same gyros its sigma covers about the share it was calibrated to, within
// the band 60-76 %: below it the sigma would be overconfident, above it
// needlessly wide. Seeds 401-402 train, 503-504 test; the calibration
// was chosen on other serials and seeds (docs/METHOD.md "Confidence").
TEST(ConfidenceTest, TrainedEnsembleConfidenceCoversFreshRecords) {
  const double mean = MeanFreshCoverage(Serials(1001, 6), sim::SimProfile::kEasy);
  std::printf("easy bench: mean fresh coverage %.3f\n", mean);
  EXPECT_GT(mean, 0.60);
  EXPECT_LT(mean, 0.76);
}

// The same on the hard bench (sim/profile.h: monitor gain drift and
// tempco, flicker, variable hops, neighbour starts, glitches and gaps).
TEST(ConfidenceTest, TrainedEnsembleConfidenceCoversFreshRecordsOnTheHardBench) {
  const double mean = MeanFreshCoverage(Serials(2001, 6), sim::SimProfile::kHard);
  std::printf("hard bench: mean fresh coverage %.3f\n", mean);
  EXPECT_GT(mean, 0.60);
  EXPECT_LT(mean, 0.76);
}

}  // namespace
}  // namespace gyrocomp
