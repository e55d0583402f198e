// The training report's per-record held-out scores (FitReport::
// heldout_records): one per record the overall validation_ratio pools,
// from the same scoring, and pooling them gives that ratio back.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/data/preprocess.h"
#include "core/live/live_score.h"
#include "core/train/fit.h"
#include "core/train/heldout_live.h"
#include "core/train/recipe_options.h"
#include "core/train/record_split.h"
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

}  // namespace
}  // namespace gyrocomp
