// The training report's per-record held-out scores (FitReport::
// heldout_records): one per record the overall validation_ratio pools,
// from the same scoring, and pooling them gives that ratio back; and its
// validation traces (FitReport::validation_traces): one per held-out
// record, from the live runs that gave those scores, decimated as
// core/train/validation_trace.h says.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "core/data/preprocess.h"
#include "core/live/live_score.h"
#include "core/train/fit.h"
#include "core/train/heldout_live.h"
#include "core/train/recipe_options.h"
#include "core/train/record_split.h"
#include "core/train/report_json.h"
#include "gtest/gtest.h"
#include "tests/testutil/scenario_records.h"

namespace gyrocomp {
namespace {

std::vector<Record> Simulated(double duration_s) {
  return testing::ScenarioRecords("DILAG-1002", 1, duration_s);
}

std::vector<std::string> Names(const std::vector<Record>& records) {
  std::vector<std::string> names;
  for (const Record& r : records) names.push_back(r.name);
  return names;
}

// The dof-weighted pool validation_ratio is documented to be.
double Pooled(const std::vector<HeldOutRecordScore>& rows) { return PooledHeldOutRatio(rows); }

// The selection records Fit scores: each record preprocessed, its tail held
// out (core/train/record_split.h).
std::vector<Record> HeldOutTails(const std::vector<Record>& raw, const Recipe& recipe) {
  std::vector<Record> clean;
  for (const Record& r : raw) clean.push_back(Preprocess(r, recipe.preprocess, nullptr).value());
  return SplitRecords(clean, recipe.validation_fraction).held_out;
}

TEST(FitHeldOutTest, TailsAreScoredThroughTheLivePathRecordByRecord) {
  const std::vector<Record> train = Simulated(900);
  const Recipe recipe = RecipeFromSpec("lm:restarts=2:max_epochs=20").value();
  const FitResult f = Fit("DILAG-1002", train, recipe).value();
  EXPECT_EQ(f.report.heldout_basis, kHeldOutTails);
  const std::vector<Record> tails = HeldOutTails(train, recipe);
  ASSERT_EQ(tails.size(), 3u);
  ASSERT_EQ(f.report.heldout_records.size(), 3u);
  for (std::size_t k = 0; k < tails.size(); ++k) {
    const HeldOutRecordScore& row = f.report.heldout_records[k];
    EXPECT_EQ(row.name, train[k].name);
    EXPECT_EQ(row.index, static_cast<int>(k));
    EXPECT_EQ(row.num_samples, 180);  // 0.2 of 900 samples
    // Exactly what `gyrocomp score` gives on that tail with this model.
    const RecordScore score = ScoreLiveRun(f.model, tails[k], RunLive(f.model, tails[k]));
    EXPECT_EQ(row.std_before_hz, score.std_before_hz) << row.name;
    EXPECT_EQ(row.std_after_hz, score.std_after_hz) << row.name;
    EXPECT_EQ(row.ratio, score.ratio) << row.name;
    EXPECT_GT(row.std_before_hz, 0.0);
  }
  // Pooled the same way, they are the overall figure (bit for bit).
  EXPECT_EQ(Pooled(f.report.heldout_records), f.report.validation_ratio);
}

TEST(FitHeldOutTest, RecordsHeldOutWholePoolToTheLeaveOneOutRatio) {
  const std::vector<Record> train = Simulated(900);
  const FitResult f =
      Fit("DILAG-1002", train, RecipeFromSpec("oe:restarts=2:ensemble=2").value()).value();
  EXPECT_EQ(f.report.heldout_basis, kHeldOutWhole);
  ASSERT_EQ(f.report.heldout_records.size(), 3u);
  std::vector<std::string> names;
  for (const HeldOutRecordScore& row : f.report.heldout_records) {
    names.push_back(row.name);
    EXPECT_GT(row.num_samples, 100);
    EXPECT_GT(row.std_before_hz, 0.0);
    EXPECT_TRUE(std::isfinite(row.std_after_hz));
    EXPECT_NEAR(row.ratio, row.std_after_hz / row.std_before_hz, 1e-12 * row.ratio);
  }
  // Training records (their heads, when a tail was held out) keep their names.
  EXPECT_EQ(names, Names(train));
  EXPECT_NEAR(Pooled(f.report.heldout_records), f.report.validation_ratio,
              1e-12 * f.report.validation_ratio);
}

TEST(FitHeldOutTest, RecordsTooShortForATailAreScoredInSampleAndSaySo) {
  // 100 samples: a 0.2 tail is 20 < kMinHeldOutSamples, nothing is held out.
  std::vector<Record> train;
  for (const Record& r : Simulated(900)) train.push_back(SliceRecord(r, 0, 100));
  const FitResult f =
      Fit("DILAG-1002", train, RecipeFromSpec("lm:restarts=1:max_epochs=5").value()).value();
  EXPECT_EQ(f.report.heldout_basis, kHeldOutTraining);
  ASSERT_EQ(f.report.heldout_records.size(), 3u);
  for (const HeldOutRecordScore& row : f.report.heldout_records) {
    EXPECT_EQ(row.num_samples, 100);
  }
  EXPECT_EQ(Pooled(f.report.heldout_records), f.report.validation_ratio);
}

// Block means of `values` in blocks of k, rounded (the header's rule,
// written out again here).
std::vector<double> Means(const std::vector<double>& values, std::size_t k) {
  std::vector<double> out;
  for (auto block = values.begin(); block != values.end();) {
    const auto next = block + std::min<std::ptrdiff_t>(k, values.end() - block);
    out.push_back(
        RoundForTrace(std::accumulate(block, next, 0.0) / static_cast<double>(next - block)));
    block = next;
  }
  return out;
}

std::vector<double> Rounded(const std::vector<AllanPoint>& curve) {
  std::vector<double> out;
  for (const AllanPoint& p : curve) out.push_back(RoundForTrace(p.adev_hz));
  return out;
}

TEST(FitHeldOutTest, TailsAreTracedAsTheLivePathCompensatedThem) {
  const std::vector<Record> train = Simulated(1800);
  const Recipe recipe = RecipeFromSpec("lm:restarts=1:max_epochs=10").value();
  const FitResult f = Fit("DILAG-1002", train, recipe).value();
  ASSERT_EQ(f.report.heldout_basis, kHeldOutTails);
  const std::vector<Record> tails = HeldOutTails(train, recipe);
  ASSERT_EQ(f.report.validation_traces.size(), tails.size());
  for (std::size_t k = 0; k < tails.size(); ++k) {
    const ValidationTrace& tr = f.report.validation_traces[k];
    const HeldOutRecordScore& row = f.report.heldout_records[k];
    EXPECT_EQ(tr.name, row.name);
    EXPECT_EQ(tr.index, row.index);
    EXPECT_EQ(tr.num_samples, row.num_samples);
    // 360 samples, 250 points at most: blocks of 2.
    ASSERT_EQ(tr.samples_per_point, 2);
    EXPECT_EQ(tr.t_s.size(), 180u);
    // What a Compensate stream answers for this tail, at every kept point.
    const LiveRun run = RunLive(f.model, tails[k]);
    EXPECT_EQ(tr.t_s, Means(tails[k].t_s, 2)) << tr.name;
    EXPECT_EQ(tr.bias_hz, Means(tails[k].bias_hz, 2)) << tr.name;
    EXPECT_EQ(tr.compensated_bias_hz, Means(run.compensation.compensated_bias_hz, 2)) << tr.name;
    EXPECT_EQ(tr.predicted_drift_hz, Means(run.compensation.predicted_drift_hz, 2)) << tr.name;
    // The Allan curves of the held-out score itself.
    const RecordScore score = ScoreLiveRun(f.model, tails[k], run);
    ASSERT_FALSE(score.adev_before.empty());
    EXPECT_EQ(tr.adev_before_hz, Rounded(score.adev_before));
    EXPECT_EQ(tr.adev_after_hz, Rounded(score.adev_after));
    EXPECT_EQ(tr.tau_s.size(), score.adev_before.size());
  }
}

TEST(FitHeldOutTest, RecordsHeldOutWholeAreTracedRawAndDecimated) {
  const std::vector<Record> train = Simulated(900);
  const FitResult f =
      Fit("DILAG-1002", train, RecipeFromSpec("oe:restarts=2:ensemble=2").value()).value();
  ASSERT_EQ(f.report.heldout_basis, kHeldOutWhole);
  ASSERT_EQ(f.report.validation_traces.size(), train.size());
  for (std::size_t k = 0; k < train.size(); ++k) {
    const ValidationTrace& tr = f.report.validation_traces[k];
    EXPECT_EQ(tr.name, train[k].name);
    EXPECT_EQ(tr.num_samples, f.report.heldout_records[k].num_samples);
    const auto n = static_cast<std::size_t>(tr.num_samples);
    ASSERT_EQ(n, train[k].size());  // the raw record, as a stream sends it
    const auto k_samples = static_cast<std::size_t>(tr.samples_per_point);
    EXPECT_EQ(k_samples, (n + 249) / 250);
    EXPECT_LE(tr.t_s.size(), 250u);
    EXPECT_EQ(tr.bias_hz, Means(train[k].bias_hz, k_samples)) << tr.name;
    EXPECT_EQ(tr.t_s, Means(train[k].t_s, k_samples)) << tr.name;
    // compensated = bias - drift per sample, so per block within rounding.
    for (std::size_t j = 0; j < tr.t_s.size(); ++j) {
      EXPECT_NEAR(tr.compensated_bias_hz[j], tr.bias_hz[j] - tr.predicted_drift_hz[j],
                  1e-6 * (std::abs(tr.bias_hz[j]) + std::abs(tr.predicted_drift_hz[j])));
    }
    EXPECT_FALSE(tr.tau_s.empty());
  }
}

TEST(FitHeldOutTest, SameSeedSameTraces) {
  const std::vector<Record> train = Simulated(900);
  const Recipe recipe = RecipeFromSpec("lm:restarts=2:max_epochs=10:seed=7").value();
  const FitResult a = Fit("DILAG-1002", train, recipe).value();
  const FitResult b = Fit("DILAG-1002", train, recipe).value();
  ASSERT_FALSE(a.report.validation_traces.empty());
  EXPECT_EQ(FitReportToJson(a.report), FitReportToJson(b.report));
  for (std::size_t k = 0; k < a.report.validation_traces.size(); ++k) {
    EXPECT_EQ(a.report.validation_traces[k].compensated_bias_hz,
              b.report.validation_traces[k].compensated_bias_hz);
  }
}

}  // namespace
}  // namespace gyrocomp
