#include "sim/scenario.h"

#include "absl/status/status.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::sim {
namespace {

using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

TEST(ScenarioTest, ParsesEveryNameAndRoundTrips) {
  for (const Scenario s : {Scenario::kStartup, Scenario::kModeHop, Scenario::kCurrentStep}) {
    const absl::StatusOr<Scenario> parsed = ParseScenario(ScenarioName(s));
    ASSERT_TRUE(parsed.ok()) << parsed.status();
    EXPECT_EQ(*parsed, s);
  }
  EXPECT_EQ(ScenarioName(Scenario::kStartup), "startup");
  EXPECT_EQ(ScenarioName(Scenario::kModeHop), "modehop");
  EXPECT_EQ(ScenarioName(Scenario::kCurrentStep), "current");
}

TEST(ScenarioTest, RejectsUnknownNames) {
  EXPECT_THAT(ParseScenario("Startup"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("startup, modehop, current")));
  EXPECT_THAT(ParseScenario(""), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(ParseScenario("mode hop"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("'mode hop'")));
}

TEST(ScenarioTest, StartTimesAndDefaultDurations) {
  EXPECT_EQ(ScenarioStartS(Scenario::kStartup), 0.0);
  EXPECT_EQ(ScenarioStartS(Scenario::kModeHop), 3600.0);
  EXPECT_EQ(ScenarioStartS(Scenario::kCurrentStep), 3600.0);
  EXPECT_EQ(ScenarioDefaultDurationS(Scenario::kStartup), 600.0);
  EXPECT_EQ(ScenarioDefaultDurationS(Scenario::kModeHop), 3600.0);
  EXPECT_EQ(ScenarioDefaultDurationS(Scenario::kCurrentStep), 3600.0);
}

}  // namespace
}  // namespace gyrocomp::sim
