// Family selection (core/train/family_select.h): every candidate is scored
// on records it was not fitted on, through the live path, and a candidate
// worse than no compensation never wins over one that is not.

#include "core/train/family_select.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/live/evaluate.h"
#include "core/metrics/pooled.h"
#include "core/train/recipe.h"
#include "core/train/recipe_options.h"
#include "gtest/gtest.h"
#include "tests/testutil/scenario_records.h"

namespace gyrocomp {
namespace {

std::vector<Record> Simulated(double duration_s) {
  return testing::ScenarioRecords("DILAG-1002", 1, duration_s);
}

CandidateScore Scored(const std::string& recipe, double pooled, double score) {
  CandidateScore c;
  c.recipe = recipe;
  c.heldout_ratio = pooled;
  c.selection_score = score;
  c.rejected = !(pooled < 1.0) || !(score < 1.0);
  return c;
}

TEST(PickCandidateTest, LowestScoreWinsTiesGoToTheEarlierOne) {
  EXPECT_EQ(PickCandidate({Scored("a", 0.2, 0.5), Scored("b", 0.3, 0.4)}), 1u);
  EXPECT_EQ(PickCandidate({Scored("a", 0.2, 0.4), Scored("b", 0.3, 0.4)}), 0u);
  EXPECT_EQ(PickCandidate({Scored("a", 0.2, 0.3), Scored("b", 0.3, 0.4)}), 0u);
}

TEST(PickCandidateTest, WorseThanNoCompensationNeverWinsOverABetterOne) {
  // "a" has the lower score, but its pooled held-out ratio is above 1: one
  // record's compensation made it worse than raw.
  EXPECT_EQ(PickCandidate({Scored("a", 1.3, 0.3), Scored("b", 0.6, 0.7)}), 1u);
  EXPECT_EQ(PickCandidate({Scored("a", 0.5, 1.2), Scored("b", 0.9, 0.95)}), 1u);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(PickCandidate({Scored("a", nan, nan), Scored("b", 0.9, 0.95)}), 1u);
  // All rejected: the least bad.
  EXPECT_EQ(PickCandidate({Scored("a", 3.0, 2.0), Scored("b", 1.5, 1.1)}), 1u);
  EXPECT_EQ(PickCandidate({Scored("a", nan, nan), Scored("b", 1.5, 1.1)}), 1u);
  EXPECT_EQ(PickCandidate({Scored("a", 1.5, 1.1), Scored("b", nan, nan)}), 0u);
}

TEST(SelectionScoreTest, EveryRecordCountsTheSame) {
  std::vector<HeldOutRecordScore> rows(2);
  rows[0].ratio = 0.3;
  rows[0].num_samples = 100;
  rows[1].ratio = 0.4;
  rows[1].num_samples = 100000;
  EXPECT_DOUBLE_EQ(SelectionScore(rows), std::sqrt((0.09 + 0.16) / 2.0));
  EXPECT_EQ(SelectionScore({}), 0.0);
}

TEST(FitFamiliesTest, ListsEveryCandidateAndStoresTheBestHeldOut) {
  const std::vector<Record> train = Simulated(900);
  Recipe recipe = RecipeByName("auto").value();
  recipe.candidates = {"oe:restarts=2:ensemble=2", "oe:restarts=2:ensemble=2:hop_tracking=0",
                       "linear"};
  const FitResult f = Fit("DILAG-1002", train, recipe).value();
  EXPECT_EQ(f.model.recipe, "auto");
  EXPECT_EQ(f.report.recipe, "auto");
  ASSERT_EQ(f.report.candidates.size(), 3u);
  std::size_t best = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const CandidateScore& c = f.report.candidates[k];
    EXPECT_EQ(c.recipe, recipe.candidates[k]);
    EXPECT_GT(c.heldout_ratio, 0.0) << c.recipe;
    EXPECT_GT(c.selection_score, 0.0) << c.recipe;
    EXPECT_GE(c.worst_record_ratio, c.selection_score * 0.999) << c.recipe;
    EXPECT_EQ(c.rejected, !(c.heldout_ratio < 1.0) || !(c.selection_score < 1.0));
    if (c.selection_score < f.report.candidates[best].selection_score) best = k;
  }
  EXPECT_EQ(f.report.selected, recipe.candidates[best]);
  EXPECT_NE(f.report.selection_reason.find(f.report.selected), std::string::npos);
  // The stored model is the winner's fit: its report's held-out records
  // are the winner's (records held out whole for both oe candidates).
  if (best < 2) {
    EXPECT_EQ(f.report.heldout_basis, kHeldOutWhole);
    EXPECT_NEAR(f.report.validation_ratio, f.report.candidates[best].heldout_ratio, 1e-15);
  }
}

TEST(FitFamiliesTest, ACandidateWithoutClosedFormHoldOutIsRefittedPerRecord) {
  const std::vector<Record> train = Simulated(900);
  Recipe recipe = RecipeByName("auto").value();
  recipe.candidates = {"linear"};
  const FitResult f = Fit("DILAG-1002", train, recipe).value();
  ASSERT_EQ(f.report.candidates.size(), 1u);
  // Each record compensated raw, as a stream would, by linear fitted on
  // the other two.
  PooledRatio pooled;
  for (std::size_t q = 0; q < train.size(); ++q) {
    std::vector<Record> others;
    for (std::size_t r = 0; r < train.size(); ++r) {
      if (r != q) others.push_back(train[r]);
    }
    const FitResult refit = Fit("DILAG-1002", others, RecipeFromSpec("linear").value()).value();
    const RecordScore s = EvaluateModel(refit.model, {train[q]}).value().records.front().score;
    pooled.Add(s.std_before_hz, s.std_after_hz, static_cast<double>(s.num_samples) - 1.0);
  }
  EXPECT_EQ(f.report.candidates.front().heldout_ratio, pooled.Ratio());
  EXPECT_EQ(f.report.selected, "linear");
}

TEST(FitFamiliesTest, RejectsCandidatesThatDoNotParseOrNest) {
  const std::vector<Record> train = Simulated(900);
  Recipe recipe = RecipeByName("auto").value();
  recipe.candidates = {"oe:no_such_key=1"};
  EXPECT_EQ(Fit("DILAG-1002", train, recipe).status().code(), absl::StatusCode::kInvalidArgument);
  recipe.candidates = {"auto"};
  EXPECT_EQ(Fit("DILAG-1002", train, recipe).status().code(), absl::StatusCode::kInvalidArgument);
  recipe.candidates = {"no_such_recipe"};
  EXPECT_EQ(Fit("DILAG-1002", train, recipe).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(FitFamiliesTest, AutoTakesOnlyTheSeed) {
  EXPECT_TRUE(RecipeFromSpec("auto:seed=7").ok());
  const absl::Status s = RecipeFromSpec("auto:hop_tracking=0").status();
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("hop_tracking"), std::string::npos) << s;
}

TEST(FitFamiliesTest, AutoIsTheDefaultAndHasBothHopFamilies) {
  EXPECT_EQ(DefaultRecipeName(), "auto");
  const Recipe r = RecipeByName(DefaultRecipeName()).value();
  EXPECT_EQ(r.candidates, (std::vector<std::string>{"oe", "oe:hop_tracking=0"}));
}

}  // namespace
}  // namespace gyrocomp
