// The simulator must not be trivially compensable: the prior art (a linear
// least-squares model of the bias step on [Ī, ΔĪ, Δ²Ī]) stays above the
// paper's compensated std ratios, even when fitted in-sample on the very
// record it compensates, and far above them when fitted on other records of
// the same gyro (how a compensation model is used); subtracting the true
// drift goes well below them, so a better (nonlinear) intensity model has
// room to win.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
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

// Min-max normalisation of the intensity fitted on some records (as the
// paper fits it on the training set).
struct IntensityScale {
  double min_v = 0.0;
  double span_v = 1.0;
};

IntensityScale FitScale(const std::vector<Record>& records) {
  double lo = records[0].intensity_v[0], hi = lo;
  for (const Record& r : records) {
    for (const double v : r.intensity_v) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  return {lo, hi - lo};
}

// Rows [1, Ī_t, ΔĪ_t, Δ²Ī_t] and targets Δb_t for t = 2 .. n-1.
void AppendRows(const Record& r, const IntensityScale& s, std::vector<Eigen::Vector4d>& x,
                std::vector<double>& y) {
  auto norm = [&](std::size_t t) { return (r.intensity_v[t] - s.min_v) / s.span_v; };
  for (std::size_t t = 2; t < r.size(); ++t) {
    const double i = norm(t), d = i - norm(t - 1);
    const double d2 = d - (norm(t - 1) - norm(t - 2));
    x.emplace_back(1.0, i, d, d2);
    y.push_back(r.bias_hz[t] - r.bias_hz[t - 1]);
  }
}

// Least-squares weights of the bias step on [1, Ī, ΔĪ, Δ²Ī].
Eigen::Vector4d FitLinear(const std::vector<Record>& records, const IntensityScale& s) {
  std::vector<Eigen::Vector4d> rows;
  std::vector<double> y;
  for (const Record& r : records) AppendRows(r, s, rows, y);
  Eigen::MatrixXd a(rows.size(), 4);
  Eigen::VectorXd b(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    a.row(k) = rows[k].transpose();
    b(k) = y[k];
  }
  return a.colPivHouseholderQr().solve(b);
}

// Std of b - Σ Δb̂ over std of b (the paper's compensation: accumulate the
// predicted steps into a drift curve and subtract it).
double CompensatedRatio(const Record& r, const IntensityScale& s, const Eigen::Vector4d& w) {
  std::vector<Eigen::Vector4d> rows;
  std::vector<double> unused;
  AppendRows(r, s, rows, unused);
  std::vector<double> compensated(r.size());
  double drift = 0.0;
  for (std::size_t t = 0; t < r.size(); ++t) {
    if (t >= 2) drift += w.dot(rows[t - 2]);
    compensated[t] = r.bias_hz[t] - drift;
  }
  return Std(compensated) / Std(r.bias_hz);
}

struct Ratios {
  double in_sample = 0.0;  // linear fit on the very record it compensates
  double held_out = 0.0;   // linear fit on two other records of the gyro
  double truth = 0.0;      // subtracting the true drift
};

// Means over three gyros x two test records (seeds 3, 4); seeds 1, 2 train
// the held-out model.
Ratios MeanRatios(Scenario scenario) {
  Ratios mean;
  int count = 0;
  for (const char* serial : {"4FLG-0001", "4FLG-0002", "4FLG-0003"}) {
    std::vector<Record> train;
    std::vector<SimulatedRecord> test;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      absl::StatusOr<SimulatedRecord> sim = Simulate(serial, scenario, seed);
      EXPECT_TRUE(sim.ok()) << sim.status();
      if (!sim.ok()) return mean;
      sim->record = Deglitched(*sim);
      if (seed <= 2) {
        train.push_back(sim->record);
      } else {
        test.push_back(*std::move(sim));
      }
    }
    const IntensityScale train_scale = FitScale(train);
    const Eigen::Vector4d held_out_w = FitLinear(train, train_scale);
    for (const SimulatedRecord& sim : test) {
      const Record& r = sim.record;
      const IntensityScale own_scale = FitScale({r});
      mean.in_sample += CompensatedRatio(r, own_scale, FitLinear({r}, own_scale));
      mean.held_out += CompensatedRatio(r, train_scale, held_out_w);
      std::vector<double> residual(r.size());
      for (std::size_t i = 0; i < r.size(); ++i) {
        residual[i] = r.bias_hz[i] - sim.truth.drift_hz[i];
      }
      mean.truth += Std(residual) / Std(r.bias_hz);
      ++count;
    }
  }
  mean.in_sample /= count;
  mean.held_out /= count;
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
  std::printf(
      "%s: linear in-sample %.3f, linear held-out %.3f, truth %.3f, "
      "paper %.3f\n",
      std::string(ScenarioName(GetParam().scenario)).c_str(), r.in_sample, r.held_out, r.truth,
      paper);
  EXPECT_GT(r.in_sample, paper);
  EXPECT_GT(r.held_out, 1.3 * paper);
  EXPECT_LT(r.truth, 0.75 * paper);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, CompensationBaselineTest,
                         ::testing::Values(Case{Scenario::kStartup, 0.116},
                                           Case{Scenario::kModeHop, 0.313},
                                           Case{Scenario::kCurrentStep, 0.152}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(ScenarioName(info.param.scenario));
                         });

}  // namespace
}  // namespace gyrocomp::sim
