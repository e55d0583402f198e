// A gyro's scale factor: SetScaleFactor, GetScaleFactor, its history,
// PutVersion's set_scale_factor_hz_per_deg_per_h, and the migration from
// schema 1, on both backends.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Optional;
using ::testing::SizeIs;

constexpr auto kNotFound = absl::StatusCode::kNotFound;
constexpr auto kInvalid = absl::StatusCode::kInvalidArgument;

class ScaleFactorTest : public RegistryTest {
 protected:
  void SetUp() override {
    RegistryTest::SetUp();
    ASSERT_EQ(Put("G1"), 1);
  }
  std::optional<double> Current(const std::string& serial = "G1") {
    auto v = registry_->GetScaleFactor(serial);
    EXPECT_THAT(v, IsOk());
    return v.ok() ? *v : std::nullopt;
  }
};

TEST_P(ScaleFactorTest, NoneUntilSet) {
  EXPECT_EQ(Current(), std::nullopt);
  GYRO_ASSERT_OK_AND_ASSIGN(auto history, registry_->ScaleFactorHistory("G1"));
  EXPECT_THAT(history, IsEmpty());
}

TEST_P(ScaleFactorTest, UnknownGyroIsNotFound) {
  EXPECT_THAT(registry_->GetScaleFactor("G2"), StatusIs(kNotFound, HasSubstr("\"G2\"")));
  EXPECT_THAT(registry_->SetScaleFactor("G2", 2.0, "me"), StatusIs(kNotFound, HasSubstr("\"G2\"")));
  EXPECT_THAT(registry_->ScaleFactorHistory("G2"), StatusIs(kNotFound));
  EXPECT_THAT(registry_->SetScaleFactor("bad serial", 2.0, "me"), StatusIs(kInvalid));
}

// Values come back bit for bit, whatever their decimal expansion.
TEST_P(ScaleFactorTest, StoresValuesExactly) {
  for (double v : {2.0, 1.0 / 1.6, 0.1 + 0.2, 6.02214076e23, 1e-300, std::nextafter(1.0, 2.0)}) {
    GYRO_ASSERT_OK_AND_ASSIGN(ScaleFactorEvent e, registry_->SetScaleFactor("G1", v, "me"));
    EXPECT_THAT(e.to_hz_per_deg_per_h, Optional(v));
    const std::optional<double> got = Current();
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(*got, v) << "stored " << *got << " for " << v;
  }
}

TEST_P(ScaleFactorTest, EveryChangeIsInTheHistory) {
  GYRO_ASSERT_OK_AND_ASSIGN(ScaleFactorEvent first,
                            registry_->SetScaleFactor("G1", 0.625, "alice"));
  EXPECT_EQ(first.serial, "G1");
  EXPECT_EQ(first.from_hz_per_deg_per_h, std::nullopt);
  EXPECT_THAT(first.to_hz_per_deg_per_h, Optional(0.625));
  EXPECT_EQ(first.actor, "alice");
  ASSERT_THAT(registry_->SetScaleFactor("G1", 0.625, "bob"), IsOk());
  ASSERT_THAT(registry_->SetScaleFactor("G1", 2.0, "bob"), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(ScaleFactorEvent cleared,
                            registry_->SetScaleFactor("G1", std::nullopt, "carol"));
  EXPECT_THAT(cleared.from_hz_per_deg_per_h, Optional(2.0));
  EXPECT_EQ(cleared.to_hz_per_deg_per_h, std::nullopt);
  EXPECT_EQ(Current(), std::nullopt);

  GYRO_ASSERT_OK_AND_ASSIGN(auto history, registry_->ScaleFactorHistory("G1"));
  ASSERT_THAT(history, SizeIs(4));
  EXPECT_EQ(history[0].id, first.id);
  EXPECT_EQ(history[3].id, cleared.id);
  for (std::size_t i = 1; i < history.size(); ++i) {
    EXPECT_GT(history[i].id, history[i - 1].id);
    EXPECT_EQ(history[i].from_hz_per_deg_per_h, history[i - 1].to_hz_per_deg_per_h);
  }
  EXPECT_EQ(history[1].actor, "bob");
  EXPECT_EQ(history[3].actor, "carol");
  EXPECT_EQ(history[0].at, first.at);
}

TEST_P(ScaleFactorTest, RefusesValuesThatAreNotPositiveAndFinite) {
  ASSERT_THAT(registry_->SetScaleFactor("G1", 2.0, "me"), IsOk());
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THAT(registry_->SetScaleFactor("G1", bad, "me"),
                StatusIs(kInvalid, HasSubstr("scale factor")));
    NewModelVersion v = MakeVersion("G1");
    v.set_scale_factor_hz_per_deg_per_h = bad;
    EXPECT_THAT(registry_->PutVersion(v), StatusIs(kInvalid));
  }
  EXPECT_THAT(Current(), Optional(2.0));
  GYRO_ASSERT_OK_AND_ASSIGN(auto history, registry_->ScaleFactorHistory("G1"));
  EXPECT_THAT(history, SizeIs(1));
  EXPECT_EQ(store_.CountRows("model_versions"), 1);
}

// Training stores the scale factor with the version; a retraining with the
// same value adds no history row, a new value does.
TEST_P(ScaleFactorTest, PutVersionSetsItInTheSameTransaction) {
  NewModelVersion v = MakeVersion("G3");
  v.set_scale_factor_hz_per_deg_per_h = 0.5;
  v.actor = "station-7";
  ASSERT_THAT(registry_->PutVersion(v), IsOk());
  EXPECT_THAT(Current("G3"), Optional(0.5));
  ASSERT_THAT(registry_->PutVersion(v), IsOk());
  v.set_scale_factor_hz_per_deg_per_h = 0.25;
  ASSERT_THAT(registry_->PutVersion(v), IsOk());
  // Without one, the gyro keeps its own.
  ASSERT_THAT(registry_->PutVersion(MakeVersion("G3")), IsOk());
  EXPECT_THAT(Current("G3"), Optional(0.25));
  GYRO_ASSERT_OK_AND_ASSIGN(auto history, registry_->ScaleFactorHistory("G3"));
  ASSERT_THAT(history, SizeIs(2));
  EXPECT_EQ(history[0].from_hz_per_deg_per_h, std::nullopt);
  EXPECT_THAT(history[1].from_hz_per_deg_per_h, Optional(0.5));
  EXPECT_THAT(history[1].to_hz_per_deg_per_h, Optional(0.25));
  EXPECT_EQ(history[1].actor, "station-7");
}

// A failure later in PutVersion's transaction (here the alias history)
// leaves the scale factor as it was.
TEST_P(ScaleFactorTest, FailedPutLeavesItUnchanged) {
  store_.RefuseHistoryInserts(true);
  NewModelVersion v = MakeVersion("G1");
  v.set_alias = "candidate";
  v.set_scale_factor_hz_per_deg_per_h = 4.0;
  EXPECT_THAT(registry_->PutVersion(v), ::testing::Not(IsOk()));
  store_.RefuseHistoryInserts(false);
  EXPECT_EQ(Current(), std::nullopt);
  EXPECT_EQ(store_.CountRows("scale_factor_history"), 0);
}

// A registry of schema 1 (before scale factors) opens, migrates, and keeps
// its gyros and versions, with no scale factor.
TEST_P(ScaleFactorTest, MigratesFromSchemaOne) {
  registry_.reset();
  if (store_.backend() == Backend::kSqlite) {
    store_.Exec(
        "DROP TABLE drift_alarms; DROP TABLE shadow_comparison_allan; DROP TABLE "
        "shadow_comparisons; "
        "DROP TABLE scale_factor_history; "
        "ALTER TABLE gyros DROP COLUMN scale_factor; "
        "PRAGMA user_version = 1");
  } else {
    store_.Exec(
        "DROP TABLE drift_alarms; DROP TABLE shadow_comparison_allan; DROP TABLE "
        "shadow_comparisons; "
        "DROP TABLE scale_factor_history; "
        "ALTER TABLE gyros DROP COLUMN scale_factor; "
        "UPDATE gyrocomp_meta SET value = '1' WHERE key = 'schema_version'");
  }
  auto reopened = store_.Open();
  ASSERT_THAT(reopened, IsOk());
  registry_ = *std::move(reopened);
  EXPECT_THAT(registry_->GetVersion("G1", 1, false), IsOk());
  EXPECT_EQ(Current(), std::nullopt);
  ASSERT_THAT(registry_->SetScaleFactor("G1", 1.5, "me"), IsOk());
  EXPECT_THAT(Current(), Optional(1.5));
}

GYRO_REGISTRY_SUITE(ScaleFactorTest);

}  // namespace
}  // namespace gyrocomp::testing
