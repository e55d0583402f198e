#include "reproduction/reproduction.h"

#include <map>
#include <string>

#include "core/train/recipe.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "reproduction/experiments.h"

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

// Pinned numbers (issue 15): pooled ratios per experiment on seeds 3001-3002,
// which no tuning or calibration ever looked at, to ±1.5 points. A change
// that moves one of them by more must say why and update docs/REPRODUCTION.md
// with it. Produced by
//   gyrocomp reproduce --first-test-seed 3001 --recipe oracle --recipe bound
//       --recipe oe --recipe linear --recipe auto --json
//   gyrocomp reproduce --profile hard --serial-count 6 --first-test-seed 3001 ...
constexpr double kPinTolerance = 0.015;

struct Pin {
  const char* recipe;
  const char* experiment;
  double ratio;
};

using Rows = std::map<std::pair<std::string, std::string>, ReproductionRow>;

Rows RunPinned(const ReproductionOptions& o) {
  auto r = RunReproduction(o);
  EXPECT_TRUE(r.ok()) << r.status();
  Rows rows;
  if (!r.ok()) return rows;
  for (const ReproductionRow& row : r->rows) rows[{row.recipe, row.experiment}] = row;
  return rows;
}

void ExpectPins(const Rows& rows, const std::vector<Pin>& pins) {
  for (const Pin& pin : pins) {
    const auto it = rows.find({pin.recipe, pin.experiment});
    ASSERT_NE(it, rows.end()) << pin.recipe << " " << pin.experiment;
    EXPECT_NEAR(it->second.ratio, pin.ratio, kPinTolerance) << pin.recipe << " " << pin.experiment;
  }
}

TEST(ReproductionPinsTest, EasyProfile) {
  ReproductionOptions o;
  o.first_test_seed = 3001;
  o.recipes = {"oracle", "bound", "oe", "linear", "auto"};
  const Rows rows = RunPinned(o);
  ExpectPins(rows, {{"oracle", "startup", 0.0553},
                    {"oracle", "modehop", 0.1301},
                    {"oracle", "current", 0.0144},
                    {"bound", "startup", 0.0553},
                    {"bound", "modehop", 0.1301},
                    {"bound", "current", 0.0144},
                    {"oe", "startup", 0.0801},
                    {"oe", "modehop", 0.1549},
                    {"oe", "current", 0.0366},
                    {"linear", "startup", 0.3173},
                    {"linear", "modehop", 0.8055},
                    {"linear", "current", 0.1762},
                    // The default chooses hop tracking on every easy serial:
                    // it is oe there.
                    {"auto", "startup", 0.0801},
                    {"auto", "modehop", 0.1549},
                    {"auto", "current", 0.0366}});
}

// Six of the hard bench's 30 serials (the documented tables use all 30).
TEST(ReproductionPinsTest, HardProfile) {
  ReproductionOptions o;
  o.profile = sim::SimProfile::kHard;
  o.serials = HardSerials(6);
  o.first_test_seed = 3001;
  o.recipes = {"oracle", "bound", "oe", "linear", "auto"};
  const Rows rows = RunPinned(o);
  ExpectPins(rows, {{"oracle", "startup", 0.0736}, {"oracle", "modehop", 0.2271},
                    {"oracle", "current", 0.0350}, {"oracle", "startup-disjoint", 0.0555},
                    {"bound", "startup", 0.2351},  {"bound", "modehop", 0.3606},
                    {"bound", "current", 0.0602},  {"bound", "startup-disjoint", 0.1913},
                    {"oe", "startup", 0.1590},     {"oe", "modehop", 1.2109},
                    {"oe", "current", 0.1246},     {"oe", "startup-disjoint", 0.4961},
                    {"linear", "startup", 0.5076}, {"linear", "modehop", 0.9212},
                    {"linear", "current", 0.3532}, {"linear", "startup-disjoint", 0.6695},
                    {"auto", "startup", 0.1747},   {"auto", "modehop", 0.5687},
                    {"auto", "current", 0.0976},   {"auto", "startup-disjoint", 0.4889}});
  // The default, pooled over these serials, does not make mode hops worse
  // than uncompensated, as oe does here (one of the six keeps oe: hop
  // tracking=0 did not beat it by a standard error on its training records).
  EXPECT_LT(rows.at({"auto", "modehop"}).ratio, 1.0);
  // The bound's interval is over serials: one per serial, the bound's own
  // ratio to itself is 1, and the default's interval holds its median.
  const ReproductionRow& oe = rows.at({"oe", "current"});
  EXPECT_EQ(oe.serial_ratios.size(), 6u);
  EXPECT_LE(oe.to_bound_lo, oe.to_bound);
  EXPECT_GE(oe.to_bound_hi, oe.to_bound);
  EXPECT_DOUBLE_EQ(rows.at({"bound", "modehop"}).to_bound, 1.0);
  EXPECT_GE(rows.at({"bound", "modehop"}).smoothing_s, 0.0);
}

}  // namespace
}  // namespace gyrocomp
