// The confidence calibration: the drift-error estimate, the fitted scale,
// and the calibrated confidence of trained models on records they never saw.

#include "core/train/confidence.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/model/model_codec.h"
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
// records of each scenario), checks its calibration on the held-out curves
// and that the scale survives the model file, and returns the mean share
// of the errors on fresh records (seed 503) that its sigma covers.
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
    EXPECT_NEAR(fit.report.confidence_coverage, kOneSigmaCoverage, 0.01) << serial;
    EXPECT_EQ(fit.model.confidence_scale, fit.report.confidence_scale);
    EXPECT_EQ(DecodeModel(EncodeModel(fit.model)).value().confidence_scale,
              fit.model.confidence_scale);
    const double coverage =
        LiveConfidenceCoverage(fit.model, Simulated(serial, 503, 1800.0, profile));
    std::printf("%s (%s): scale %.3f, fresh coverage %.3f\n", serial.c_str(),
                std::string(sim::SimProfileName(profile)).c_str(), fit.model.confidence_scale,
                coverage);
    coverage_sum += coverage;
    ++gyros;
  }
  return gyros > 0 ? coverage_sum / gyros : 0.0;
}

// The default recipe's ensemble gets a confidence calibrated on its
// leave-one-record-out curves; on fresh records of the same gyros it covers
// about the share it was calibrated to. Seeds 401-402 train, 503 tests;
// neither was used to choose the window or the rule.
TEST(ConfidenceTest, TrainedEnsembleConfidenceCoversFreshRecords) {
  // Leave-one-record-out errors are those of a model that saw one record
  // of a scenario less, so the calibrated sigma is conservative on fresh
  // records (measured: 0.855 / 0.847 / 0.987); a sigma that covered less
  // than 60 % would be overconfident, one that covered everything useless.
  const double mean =
      MeanFreshCoverage({"DILAG-1001", "DILAG-1002", "DILAG-1003"}, sim::SimProfile::kEasy);
  EXPECT_GT(mean, 0.60);
  EXPECT_LT(mean, 0.98);
}

// The same on the hard bench (sim/profile.h: monitor gain drift and
// tempco, flicker, variable hops, neighbour starts, glitches and gaps).
TEST(ConfidenceTest, TrainedEnsembleConfidenceCoversFreshRecordsOnTheHardBench) {
  // Measured 0.873 / 0.834 / 0.761 (mean 0.823): conservative, as on the
  // easy bench, for the same reason.
  const double mean =
      MeanFreshCoverage({"DILAG-2001", "DILAG-2002", "DILAG-2003"}, sim::SimProfile::kHard);
  EXPECT_GT(mean, 0.60);
  EXPECT_LT(mean, 0.95);
}

}  // namespace
}  // namespace gyrocomp
