#include "reproduction/reproduction.h"

#include <map>
#include <string>

#include "core/train/recipe.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

// The paper's experiment on simulated benches (docs/REPRODUCTION.md): three
// serials, trained on records of every scenario, scored on fresh seeds.
class ReproductionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ReproductionOptions o;
    o.recipes = {"oracle", DefaultRecipeName(), "linear"};
    auto r = RunReproduction(o);
    ASSERT_TRUE(r.ok()) << r.status();
    for (const ReproductionRow& row : r->rows) {
      (*rows_)[{row.recipe, row.scenario}] = row;
    }
  }
  static const ReproductionRow& Row(const std::string& recipe, sim::Scenario s) {
    return rows_->at({recipe, s});
  }
  static inline std::map<std::pair<std::string, sim::Scenario>, ReproductionRow>* rows_ =
      new std::map<std::pair<std::string, sim::Scenario>, ReproductionRow>();
};

TEST_F(ReproductionTest, DefaultRecipeBeatsLinearOnEveryScenario) {
  for (const PaperResult& paper : PaperResults()) {
    const std::string scenario(sim::ScenarioName(paper.scenario));
    EXPECT_LT(Row(DefaultRecipeName(), paper.scenario).ratio, Row("linear", paper.scenario).ratio)
        << scenario;
    EXPECT_EQ(Row(DefaultRecipeName(), paper.scenario).serial_ratios.size(), 3u);
  }
}

// The acceptance test: the paper's ratios (0.116 start-up, 0.313
// mode hops, 0.152 current steps) are beaten on every scenario.
TEST_F(ReproductionTest, DefaultRecipeBeatsThePaperOnEveryScenario) {
  for (const PaperResult& paper : PaperResults()) {
    EXPECT_LT(Row(DefaultRecipeName(), paper.scenario).ratio, paper.ratio)
        << sim::ScenarioName(paper.scenario);
  }
}

// Nothing trained on intensity beats subtracting the simulator's true drift
// by more than noise: if it did, the test records leaked into training.
TEST_F(ReproductionTest, NoRecipeBeatsTheOracleFloorByMuch) {
  for (const PaperResult& paper : PaperResults()) {
    const ReproductionRow& oracle = Row("oracle", paper.scenario);
    EXPECT_GT(oracle.ratio, 0.0);
    EXPECT_GT(Row(DefaultRecipeName(), paper.scenario).ratio, 0.8 * oracle.ratio);
  }
}

TEST_F(ReproductionTest, RawSpreadIsThePapersOrderOfMagnitude) {
  for (const PaperResult& paper : PaperResults()) {
    const ReproductionRow& row = Row("linear", paper.scenario);
    EXPECT_GT(row.std_before_hz, paper.std_before_hz / 3);
    EXPECT_LT(row.std_before_hz, paper.std_before_hz * 3);
  }
}

}  // namespace
}  // namespace gyrocomp
