#include "core/train/fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/live/evaluate.h"
#include "core/model/model_codec.h"
#include "core/train/recipe.h"
#include "core/train/recipe_options.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "sim/simulator.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

std::vector<Record> Simulated(std::uint64_t first_seed, double duration_s = 900) {
  sim::SimOptions o;
  o.duration_s = duration_s;
  std::vector<Record> out;
  for (sim::Scenario s :
       {sim::Scenario::kStartup, sim::Scenario::kModeHop, sim::Scenario::kCurrentStep}) {
    sim::SimulatedRecord r = sim::Simulate("DILAG-1002", s, first_seed, o).value();
    r.record.name = std::string(sim::ScenarioName(s));
    out.push_back(std::move(r.record));
  }
  return out;
}

Recipe Quick(const std::string& spec) { return RecipeFromSpec(spec).value(); }

TEST(FitTest, SameRecordsAndRecipeGiveTheSameBits) {
  const std::vector<Record> train = Simulated(1);
  for (const char* spec : {"oe:restarts=4:ensemble=4", "lm:restarts=2:max_epochs=20", "linear"}) {
    const FitResult a = Fit("DILAG-1002", train, Quick(spec)).value();
    const FitResult b = Fit("DILAG-1002", train, Quick(spec)).value();
    EXPECT_EQ(EncodeModel(a.model), EncodeModel(b.model)) << spec;
    EXPECT_EQ(a.report.data_fingerprint, b.report.data_fingerprint);
  }
}

TEST(FitTest, ReportDescribesTheModel) {
  const std::vector<Record> train = Simulated(1);
  const FitResult f = Fit("DILAG-1002", train, Quick("oe:restarts=6:ensemble=3")).value();
  EXPECT_EQ(f.model.serial, "DILAG-1002");
  EXPECT_EQ(f.report.recipe, "oe:restarts=6:ensemble=3");
  EXPECT_EQ(f.report.ensemble_size, 3);
  EXPECT_EQ(f.model.ensemble.size(), 3u);
  EXPECT_EQ(f.report.layer_sizes, (std::vector<int>{3, 20, 1}));
  EXPECT_TRUE(f.model.anchored);
  EXPECT_EQ(f.report.num_records, 3);
  EXPECT_GT(f.report.train_rmse_hz, 0.0);
  EXPECT_GT(f.report.validation_rmse_hz, 0.0);
  // Records held out whole (leave one out; here each record is the only one
  // of its scenario, so the figure is large but finite).
  EXPECT_GT(f.report.validation_ratio, 0.0);
  EXPECT_TRUE(std::isfinite(f.report.validation_ratio));
  EXPECT_EQ(f.report.data_fingerprint, FingerprintRecords(train));
}

// The model's sample period is the median spacing, as scoring measures it:
// a gap in the first training record (91 samples dropped of 900, mean
// spacing 1.11 s) must not make every gap-free record "another period".
TEST(FitTest, AGapInATrainingRecordDoesNotShiftTheSamplePeriod) {
  std::vector<Record> train = Simulated(1);
  Record& first = train.front();
  const auto drop = [](std::vector<double>& column) {
    if (!column.empty()) column.erase(column.begin() + 100, column.begin() + 191);
  };
  for (std::vector<double>* column :
       {&first.t_s, &first.bias_hz, &first.intensity_v, &first.temperature_c, &first.current_ma}) {
    drop(*column);
  }
  const FitResult f = Fit("DILAG-1002", train, Quick("linear")).value();
  EXPECT_EQ(f.model.sample_period_s, 1.0);
  EXPECT_THAT(EvaluateModel(f.model, Simulated(2)), IsOk());
}

// The default recipe compensates fresh records of the same gyro well below
// their raw spread and beats the prior art (the full three-serial
// comparison is tests/reproduction/reproduction_test.cc).
TEST(FitTest, DefaultRecipeCompensatesFreshRecords) {
  const std::vector<Record> train = Simulated(1, 1800);
  const std::vector<Record> test = Simulated(2001, 1800);
  const FitResult best =
      Fit("DILAG-1002", train, RecipeByName(DefaultRecipeName()).value()).value();
  const FitResult linear = Fit("DILAG-1002", train, RecipeByName("linear").value()).value();
  const double best_ratio = EvaluateModel(best.model, test).value().overall.ratio;
  const double linear_ratio = EvaluateModel(linear.model, test).value().overall.ratio;
  EXPECT_LT(best_ratio, 0.5);
  EXPECT_LT(best_ratio, linear_ratio);
}

TEST(FitTest, ProgressIsReportedAndCancelStopsWithoutAModel) {
  const std::vector<Record> train = Simulated(1);
  std::vector<std::string> phases;
  FitHooks hooks;
  hooks.on_progress = [&](const FitProgress& p) { phases.push_back(p.phase); };
  ASSERT_TRUE(Fit("DILAG-1002", train, Quick("lm:restarts=2:max_epochs=5"), hooks).ok());
  EXPECT_EQ(phases.front(), "preprocess");
  EXPECT_EQ(phases.back(), "select");
  EXPECT_NE(std::find(phases.begin(), phases.end(), "train"), phases.end());

  FitHooks cancel;
  cancel.cancelled = [] { return true; };
  EXPECT_THAT(Fit("DILAG-1002", train, Quick("oe"), cancel),
              StatusIs(absl::StatusCode::kCancelled));
}

TEST(FitTest, BadInputIsRejectedWithTheRecordNamed) {
  std::vector<Record> train = Simulated(1);
  EXPECT_THAT(Fit("DILAG-1002", {}, Quick("oe")), StatusIs(absl::StatusCode::kInvalidArgument));
  train[1].bias_hz[17] = std::nan("");
  EXPECT_THAT(Fit("DILAG-1002", train, Quick("oe")),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("modehop")));
  Recipe bad = Quick("oe");
  bad.hidden = {0};
  EXPECT_THAT(Fit("DILAG-1002", Simulated(1), bad), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(RecipeSpecTest, ParsesOverridesAndNamesTheBadPart) {
  const Recipe r = RecipeFromSpec("oe:hidden=2,3:restarts=7:ensemble=7:oe_level_scale=12").value();
  EXPECT_EQ(r.name, "oe:hidden=2,3:restarts=7:ensemble=7:oe_level_scale=12");
  EXPECT_EQ(r.hidden, (std::vector<int>{2, 3}));
  EXPECT_EQ(r.restarts, 7);
  EXPECT_EQ(r.oe_level_scale, 12.0);
  EXPECT_THAT(RecipeFromSpec("nope"), StatusIs(absl::StatusCode::kNotFound));
  EXPECT_THAT(RecipeFromSpec("oe:restarts"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("'restarts'")));
  EXPECT_THAT(RecipeFromSpec("oe:restarts=0"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("restarts")));
  EXPECT_THAT(RecipeFromSpec("oe:oe_rate_min=10:oe_rate_max=5"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("oe_rate_min")));
}

}  // namespace
}  // namespace gyrocomp
