// The simulator must not be trivially compensable: the prior art (a linear
// least-squares model of the bias step on [Ī, ΔĪ, Δ²Ī], here even fitted
// in-sample on the very record it compensates) stays above the paper's
// compensated std ratios, while subtracting the true drift goes well below
// them, so a better (nonlinear) intensity model has room to win.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "gtest/gtest.h"
#include "sim/simulator.h"

namespace gyrocomp::sim {
namespace {

double Std(const std::vector<double>& v) {
  double m = 0.0;
  for (const double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0.0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Glitch samples (known from the truth) replaced by their neighbours' mean.
Record Deglitched(const SimulatedRecord& sim) {
  Record r = sim.record;
  for (const std::size_t i : sim.truth.bias_glitch_indices) {
    r.bias_hz[i] = 0.5 * (r.bias_hz[i - 1] + r.bias_hz[i + 1]);
  }
  for (const std::size_t i : sim.truth.intensity_glitch_indices) {
    r.intensity_v[i] = 0.5 * (r.intensity_v[i - 1] + r.intensity_v[i + 1]);
  }
  return r;
}

// Std of b - Σ Δb̂ over std of b, where Δb̂_t = w · [1, Ī_t, ΔĪ_t, Δ²Ī_t] is
// the least-squares fit on this record (min-max normalised as in the paper).
double LinearCompensationRatio(const Record& r) {
  const std::size_t n = r.size();
  double i_min = r.intensity_v[0], i_max = r.intensity_v[0];
  for (const double v : r.intensity_v) {
    i_min = std::min(i_min, v);
    i_max = std::max(i_max, v);
  }
  auto norm = [&](std::size_t t) {
    return (r.intensity_v[t] - i_min) / (i_max - i_min);
  };
  Eigen::MatrixXd x(n - 2, 4);
  Eigen::VectorXd y(n - 2);
  for (std::size_t t = 2; t < n; ++t) {
    const double i = norm(t), d = i - norm(t - 1);
    const double d2 = d - (norm(t - 1) - norm(t - 2));
    x.row(t - 2) << 1.0, i, d, d2;
    y(t - 2) = r.bias_hz[t] - r.bias_hz[t - 1];
  }
  const Eigen::VectorXd w = x.colPivHouseholderQr().solve(y);
  const Eigen::VectorXd step = x * w;
  std::vector<double> compensated(n);
  double drift = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    if (t >= 2) drift += step(t - 2);
    compensated[t] = r.bias_hz[t] - drift;
  }
  return Std(compensated) / Std(r.bias_hz);
}

struct Ratios {
  double linear = 0.0;
  double truth = 0.0;
};

Ratios MeanRatios(Scenario scenario) {
  Ratios mean;
  int count = 0;
  for (const char* serial : {"4FLG-0001", "4FLG-0002", "4FLG-0003"}) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const absl::StatusOr<SimulatedRecord> sim = Simulate(serial, scenario, seed);
      EXPECT_TRUE(sim.ok()) << sim.status();
      if (!sim.ok()) continue;
      const Record r = Deglitched(*sim);
      std::vector<double> residual(r.size());
      for (std::size_t i = 0; i < r.size(); ++i) {
        residual[i] = r.bias_hz[i] - sim->truth.drift_hz[i];
      }
      mean.truth += Std(residual) / Std(r.bias_hz);
      mean.linear += LinearCompensationRatio(r);
      ++count;
    }
  }
  mean.linear /= count;
  mean.truth /= count;
  return mean;
}

// Paper's after/before: start-up 11.6 %, mode hop 31.3 %, current 15.2 %.
struct Case {
  Scenario scenario;
  double paper_ratio;
};

class CompensationBaselineTest : public ::testing::TestWithParam<Case> {};

TEST_P(CompensationBaselineTest, LinearModelFallsShortTruthGoesWellBelow) {
  const Ratios r = MeanRatios(GetParam().scenario);
  const double paper = GetParam().paper_ratio;
  EXPECT_GT(r.linear, 1.2 * paper) << "linear " << r.linear;
  EXPECT_LT(r.truth, 0.7 * paper) << "truth " << r.truth;
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, CompensationBaselineTest,
    ::testing::Values(Case{Scenario::kStartup, 0.116},
                      Case{Scenario::kModeHop, 0.313},
                      Case{Scenario::kCurrentStep, 0.152}),
    [](const ::testing::TestParamInfo<Case>& info) {
      return std::string(ScenarioName(info.param.scenario));
    });

}  // namespace
}  // namespace gyrocomp::sim
