// Family selection (core/train/family_select.h): every candidate is scored
// on records it was not fitted on, through the live path, and a candidate
// worse than no compensation never wins over one that is not.

#include "core/train/family_select.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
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

// Records "r0".. with the given held-out ratios.
std::vector<HeldOutRecordScore> Rows(const std::vector<double>& ratios) {
  std::vector<HeldOutRecordScore> rows;
  for (std::size_t r = 0; r < ratios.size(); ++r) {
    HeldOutRecordScore row;
    row.name = absl::StrCat("r", r);
    row.index = static_cast<int>(r);
    row.num_samples = 3600;
    row.ratio = ratios[r];
    rows.push_back(row);
  }
  return rows;
}

// A candidate scored as FitFamilies scores it; `pooled` stands for its
// pooled held-out ratio.
CandidateHeldOut Scored(const std::string& recipe, double pooled,
                        const std::vector<double>& ratios) {
  CandidateHeldOut c;
  c.records = Rows(ratios);
  c.score.recipe = recipe;
  c.score.heldout_ratio = pooled;
  c.score.selection_score = SelectionScore(c.records);
  c.score.rejected = !(pooled < 1.0) || !(c.score.selection_score < 1.0);
  return c;
}

TEST(PickCandidateTest, TheDefaultStaysUnlessBeatenByMoreThanOneStandardError) {
  // Lower on every record by about the same factor: beyond the noise.
  EXPECT_EQ(PickCandidate({Scored("a", 0.3, {0.2, 0.4, 0.3, 0.5}),
                           Scored("b", 0.2, {0.1, 0.21, 0.14, 0.26})}),
            1u);
  // Lower on average (geometric mean 0.26 against 0.29), but only by one
  // record's luck: within one standard error, the default stays.
  EXPECT_EQ(PickCandidate(
                {Scored("a", 0.3, {0.2, 0.4, 0.3, 0.3}), Scored("b", 0.2, {0.4, 0.4, 0.3, 0.1})}),
            0u);
  // Equal: the default.
  EXPECT_EQ(PickCandidate({Scored("a", 0.3, {0.2, 0.4}), Scored("b", 0.3, {0.2, 0.4})}), 0u);
  // Of two that beat the default, the lower score.
  EXPECT_EQ(PickCandidate({Scored("a", 0.3, {0.4, 0.4, 0.4}), Scored("b", 0.2, {0.2, 0.21, 0.2}),
                           Scored("c", 0.1, {0.1, 0.11, 0.1})}),
            2u);
  // One record gives no estimate of the noise: the default.
  EXPECT_EQ(PickCandidate({Scored("a", 0.5, {0.5}), Scored("b", 0.1, {0.1})}), 0u);
}

TEST(PickCandidateTest, OneBadRecordDoesNotOutweighTheOthers) {
  // The default is far better on five records and worse than raw on one
  // (a mode only that record visited): its geometric mean is lower, and the
  // alternative does not beat it.
  const CandidateHeldOut tracked = Scored("oe", 0.29, {0.07, 0.07, 0.15, 1.3, 0.06, 0.06});
  const CandidateHeldOut untracked =
      Scored("oe:hop_tracking=0", 0.71, {0.08, 0.09, 0.8, 0.3, 0.1, 0.1});
  EXPECT_LT(tracked.score.selection_score, untracked.score.selection_score);
  EXPECT_EQ(PickCandidate({tracked, untracked}), 0u);
}

TEST(PickCandidateTest, WorseThanNoCompensationNeverWinsOverABetterOne) {
  // "a" is far better on most records, but its pooled held-out ratio is
  // above 1: one record's compensation made it worse than raw.
  EXPECT_EQ(PickCandidate({Scored("a", 1.3, {0.1, 0.1, 0.1}), Scored("b", 0.6, {0.7, 0.7, 0.7})}),
            1u);
  EXPECT_EQ(PickCandidate({Scored("a", 0.5, {1.2, 1.3}), Scored("b", 0.9, {0.95, 0.9})}), 1u);
  // A rejected alternative never replaces the default, however low.
  EXPECT_EQ(PickCandidate({Scored("a", 0.6, {0.7, 0.7, 0.7}), Scored("b", 1.3, {0.1, 0.1, 0.1})}),
            0u);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(PickCandidate({Scored("a", nan, {nan, nan}), Scored("b", 0.9, {0.95, 0.9})}), 1u);
  EXPECT_EQ(PickCandidate({Scored("a", 0.9, {0.95, 0.9}), Scored("b", 0.5, {nan, 0.1})}), 0u);
  // All rejected: the least bad.
  EXPECT_EQ(PickCandidate({Scored("a", 3.0, {2.0, 2.0}), Scored("b", 1.5, {1.1, 1.1})}), 1u);
  EXPECT_EQ(PickCandidate({Scored("a", nan, {nan}), Scored("b", 1.5, {1.1, 1.1})}), 1u);
  EXPECT_EQ(PickCandidate({Scored("a", 1.5, {1.1, 1.1}), Scored("b", nan, {nan})}), 0u);
}

TEST(SelectionScoreTest, GeometricMeanEveryRecordCountsTheSame) {
  std::vector<HeldOutRecordScore> rows = Rows({0.3, 0.4});
  rows[1].num_samples = 100000;
  EXPECT_DOUBLE_EQ(SelectionScore(rows), std::sqrt(0.3 * 0.4));
  EXPECT_EQ(SelectionScore({}), 0.0);
  EXPECT_TRUE(std::isnan(SelectionScore(Rows({0.3, 0.0}))));
  EXPECT_TRUE(std::isnan(SelectionScore(Rows({0.3, std::nan("")}))));
}

TEST(ComparePairedTest, MeanAndStandardErrorOfTheLogRatioDifferences) {
  const PairedComparison c = ComparePaired(Rows({0.2, 0.4, 0.5}), Rows({0.1, 0.4, 0.25}));
  ASSERT_EQ(c.records, 3);
  const double l = std::log(0.5);
  EXPECT_NEAR(c.mean_log_diff, 2.0 * l / 3.0, 1e-15);
  // d = (l, 0, l): sample variance (2 (l/3)^2 + (2l/3)^2) / 2 = l^2 / 3.
  EXPECT_NEAR(c.standard_error, std::sqrt(l * l / 3.0 / 3.0), 1e-15);
  EXPECT_TRUE(BeatsDefault(c));
  EXPECT_FALSE(BeatsDefault(ComparePaired(Rows({0.1, 0.4, 0.25}), Rows({0.2, 0.4, 0.5}))));
  // Not the same records: no evidence.
  std::vector<HeldOutRecordScore> other = Rows({0.1, 0.2, 0.25});
  other[1].name = "elsewhere";
  EXPECT_EQ(ComparePaired(Rows({0.2, 0.4, 0.5}), other).records, 0);
  EXPECT_EQ(ComparePaired(Rows({0.2, 0.4}), Rows({0.1})).records, 0);
  EXPECT_FALSE(BeatsDefault(ComparePaired(Rows({0.2, 0.4}), Rows({0.1}))));
  EXPECT_FALSE(BeatsDefault(ComparePaired(Rows({0.2}), Rows({0.1}))));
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
  for (std::size_t k = 0; k < 3; ++k) {
    const CandidateScore& c = f.report.candidates[k];
    EXPECT_EQ(c.recipe, recipe.candidates[k]);
    EXPECT_GT(c.heldout_ratio, 0.0) << c.recipe;
    EXPECT_GT(c.selection_score, 0.0) << c.recipe;
    EXPECT_GE(c.worst_record_ratio, c.selection_score * 0.999) << c.recipe;
    EXPECT_EQ(c.rejected, !(c.heldout_ratio < 1.0) || !(c.selection_score < 1.0));
  }
  std::size_t best = 0;
  while (best < 3 && recipe.candidates[best] != f.report.selected) ++best;
  ASSERT_LT(best, 3u) << f.report.selected;
  EXPECT_NE(f.report.selection_reason.find(f.report.selected), std::string::npos);
  // The default stays unless it is rejected or another beats it; the
  // reason says which.
  const CandidateScore& first = f.report.candidates[0];
  if (best == 0) {
    EXPECT_FALSE(first.rejected);
    EXPECT_NE(f.report.selection_reason.find("the default, kept"), std::string::npos)
        << f.report.selection_reason;
  } else if (first.rejected) {
    EXPECT_NE(f.report.selection_reason.find("worse than no compensation"), std::string::npos)
        << f.report.selection_reason;
  } else {
    EXPECT_LT(f.report.candidates[best].selection_score, f.report.candidates[0].selection_score);
    EXPECT_NE(f.report.selection_reason.find("beat the default"), std::string::npos)
        << f.report.selection_reason;
  }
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
