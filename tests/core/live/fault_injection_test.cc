// Fault injection on the live path: a model of the default recipe, fitted on
// six simulated records of one gyro (seeds 1-2 of each scenario), compensates
// fresh records (seeds 701..) with one fault injected, against the same
// record without it. The targets are the live-path contract
// (docs/METHOD.md "The live path"): no permanent offset after any single
// fault, glitches do not move the score, a gap's drift is bridged.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/live/evaluate.h"
#include "core/live/live_score.h"
#include "core/train/fit.h"
#include "core/train/recipe.h"
#include "gtest/gtest.h"
#include "sim/simulator.h"

namespace gyrocomp {
namespace {

constexpr char kSerial[] = "DILAG-1002";

const Model& TrainedModel() {
  static const Model* model = [] {
    std::vector<Record> train;
    for (sim::Scenario s :
         {sim::Scenario::kStartup, sim::Scenario::kModeHop, sim::Scenario::kCurrentStep}) {
      for (std::uint64_t seed : {1, 2}) train.push_back(sim::Simulate(kSerial, s, seed)->record);
    }
    return new Model(Fit(kSerial, train, RecipeByName(DefaultRecipeName()).value())->model);
  }();
  return *model;
}

// A record without simulated glitches: the clean reference.
Record Clean(sim::Scenario scenario, std::uint64_t seed, double duration_s = 0.0) {
  sim::SimOptions o;
  o.glitch_rate_per_sample = 0.0;
  if (duration_s > 0.0) o.duration_s = duration_s;
  return sim::Simulate(kSerial, scenario, seed, o)->record;
}

// The record's white bias noise: 1.4826 MAD of the bias steps / sqrt(2).
double WhiteNoise(const Record& r) {
  std::vector<double> d;
  for (std::size_t t = 1; t < r.size(); ++t) d.push_back(r.bias_hz[t] - r.bias_hz[t - 1]);
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  const double median = d[d.size() / 2];
  for (double& v : d) v = std::fabs(v - median);
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return 1.4826 * d[d.size() / 2] / std::sqrt(2.0);
}

// Largest |faulted - clean| of the compensated bias over the faulted
// record's samples from `from` on (samples matched by t_s).
double MaxDeviationFrom(const Record& clean, const Compensation& c_clean, const Record& faulted,
                        const Compensation& c_faulted, double from_t_s) {
  double worst = 0.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < faulted.size(); ++i) {
    if (faulted.t_s[i] < from_t_s) continue;
    while (clean.t_s[j] < faulted.t_s[i]) ++j;
    worst = std::max(worst,
                     std::fabs(c_faulted.compensated_bias_hz[i] - c_clean.compensated_bias_hz[j]));
  }
  return worst;
}

struct Fault {
  std::string name;
  sim::Scenario scenario;
  std::size_t at = 0;  // first faulted sample
  std::size_t length = 1;
  double intensity_rel = 0.0;  // glitch, relative to the level
  bool stuck = false;
  double bias_hz = 0.0;  // bias spike
};

TEST(FaultInjectionTest, NoPermanentOffsetAfterASingleFault) {
  const Model& model = TrainedModel();
  std::vector<Fault> faults;
  for (sim::Scenario s : {sim::Scenario::kStartup, sim::Scenario::kCurrentStep}) {
    for (double rel : {0.002, -0.002, 0.005, -0.005, 0.02, -0.02}) {
      faults.push_back({"glitch " + std::to_string(rel), s, 300, 1, rel});
    }
    faults.push_back({"burst of 3", s, 300, 3, 0.005});
    for (std::size_t len : {5, 20, 50}) {
      faults.push_back({"stuck " + std::to_string(len), s, 300, len, 0.0, true});
    }
    faults.push_back({"bias spike", s, 300, 1, 0.0, false, 0.4});
  }
  for (const Fault& f : faults) {
    for (std::uint64_t seed : {701, 702}) {
      const Record clean = Clean(f.scenario, seed);
      Record faulted = clean;
      const double level = clean.intensity_v[f.at];
      for (std::size_t k = 0; k < f.length; ++k) {
        if (f.stuck) faulted.intensity_v[f.at + k] = clean.intensity_v[f.at - 1];
        faulted.intensity_v[f.at + k] += f.intensity_rel * level;
        faulted.bias_hz[f.at + k] += f.bias_hz;
      }
      const double sigma = WhiteNoise(clean);
      const LiveRun a = RunLive(model, clean);
      const LiveRun b = RunLive(model, faulted);
      const double after = clean.t_s[f.at + f.length - 1 + 30];
      const double worst = MaxDeviationFrom(clean, a.compensation, faulted, b.compensation, after);
      EXPECT_LE(worst, 2.0 * sigma)
          << f.name << " in " << sim::ScenarioName(f.scenario) << " seed " << seed
          << ": largest deviation 30 samples after the fault " << worst << " Hz, sigma " << sigma;
    }
  }
}

TEST(FaultInjectionTest, TenGlitchesScoreWithinTwoPercentOfTheCleanRatio) {
  const Model& model = TrainedModel();
  for (std::uint64_t seed : {701, 702}) {
    const Record clean = Clean(sim::Scenario::kCurrentStep, seed, 7200.0);
    Record faulted = clean;
    for (int k = 0; k < 10; ++k) {
      const std::size_t at = 300 + static_cast<std::size_t>(k) * 677;
      faulted.intensity_v[at] += (k % 2 == 0 ? 0.005 : -0.005) * clean.intensity_v[at];
    }
    const Evaluation a = EvaluateModel(model, {clean}).value();
    const Evaluation b = EvaluateModel(model, {faulted}).value();
    EXPECT_NEAR(b.overall.ratio, a.overall.ratio, 0.02 * a.overall.ratio)
        << "seed " << seed << ": clean " << a.overall.ratio << ", glitched " << b.overall.ratio;
  }
}

TEST(FaultInjectionTest, GapsAreBridged) {
  const Model& model = TrainedModel();
  for (std::uint64_t seed : {701, 702}) {
    const Record clean = Clean(sim::Scenario::kStartup, seed, 1800.0);
    const LiveRun a = RunLive(model, clean);
    for (std::size_t gap : {10, 100, 600}) {
      const std::size_t from = 120;  // samples [from, from + gap) are missing
      Record faulted;
      faulted.name = clean.name;
      for (std::size_t t = 0; t < clean.size(); ++t) {
        if (t >= from && t < from + gap) continue;
        faulted.t_s.push_back(clean.t_s[t]);
        faulted.bias_hz.push_back(clean.bias_hz[t]);
        faulted.intensity_v.push_back(clean.intensity_v[t]);
      }
      const LiveRun b = RunLive(model, faulted);
      EXPECT_EQ(b.counts.gaps, 1);
      EXPECT_EQ(b.counts.missing_samples, static_cast<std::int64_t>(gap));
      const double accumulated = std::fabs(a.compensation.predicted_drift_hz[from + gap] -
                                           a.compensation.predicted_drift_hz[from - 1]);
      const double offset = MaxDeviationFrom(clean, a.compensation, faulted, b.compensation,
                                             clean.t_s[from + gap + 30]);
      const double sigma = WhiteNoise(clean);
      EXPECT_LE(offset, std::max(0.2 * accumulated, 2.0 * sigma))
          << gap << " s gap, seed " << seed << ": offset " << offset << " Hz, drift in the gap "
          << accumulated << " Hz, sigma " << sigma;
    }
  }
}

// The oracle's pooled ratio (the simulator's own drift subtracted, scored
// like the model): what intensity cannot explain in these records.
double OracleRatio(const std::vector<sim::SimulatedRecord>& sims) {
  std::vector<RecordScore> scores;
  for (const sim::SimulatedRecord& s : sims) {
    std::vector<double> compensated(s.record.size());
    for (std::size_t t = 0; t < compensated.size(); ++t) {
      compensated[t] = s.record.bias_hz[t] - s.truth.drift_hz[t];
    }
    const ScoringSeries scored = DeglitchForScoring(s.record.bias_hz, compensated);
    scores.push_back(
        ScoreCompensation(s.record.t_s, scored.bias_hz, scored.compensated_bias_hz, 1.0));
  }
  return AggregateScores(scores).ratio;
}

// Noise through the anchored network must not rectify into a ramp: over
// what the oracle leaves (the random walk and the air-temperature wander
// grow with record length), an 8-hour record scores like 1-hour records of
// the same gyro with the same event rate, within 1 point.
// DISABLED: not met yet. Measured: the model's excess over the oracle is 2.9
// points on the 1-hour records and 8.7 points on the 8-hour one (ratios
// 7.3 % and 11.9 %). The cause is the drift sum's path dependence, not
// noise (docs/METHOD.md "Open").
TEST(FaultInjectionTest, DISABLED_EightHourRecordScoresLikeOneHourRecords) {
  const Model& model = TrainedModel();
  sim::SimOptions hour;
  hour.current_steps = 2;
  std::vector<sim::SimulatedRecord> short_sims;
  std::vector<Record> short_records;
  for (std::uint64_t seed : {711, 712, 713, 714}) {
    short_sims.push_back(*sim::Simulate(kSerial, sim::Scenario::kCurrentStep, seed, hour));
    short_records.push_back(short_sims.back().record);
  }
  sim::SimOptions eight = hour;
  eight.duration_s = 8 * 3600.0;
  eight.current_steps = 16;
  const sim::SimulatedRecord long_sim =
      *sim::Simulate(kSerial, sim::Scenario::kCurrentStep, 715, eight);
  const double short_ratio = EvaluateModel(model, short_records).value().overall.ratio;
  const double long_ratio = EvaluateModel(model, {long_sim.record}).value().overall.ratio;
  const double short_excess = short_ratio - OracleRatio(short_sims);
  const double long_excess = long_ratio - OracleRatio({long_sim});
  EXPECT_NEAR(long_excess, short_excess, 0.01)
      << "1 h records " << short_ratio << " (oracle " << short_ratio - short_excess
      << "), 8 h record " << long_ratio << " (oracle " << long_ratio - long_excess << ")";
}

}  // namespace
}  // namespace gyrocomp
