// Drift alarms kept in the registry: AppendAlarm, ListAlarms (prefix,
// newest first, limit), argument checks and the migration from schema 3,
// on both backends.

#include <cstdint>
#include <string>
#include <vector>

#include "absl/time/time.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;

constexpr auto kNotFound = absl::StatusCode::kNotFound;
constexpr auto kInvalid = absl::StatusCode::kInvalidArgument;

StoredAlarm Alarm(const std::string& serial, bool raised, std::int64_t at_s) {
  StoredAlarm a;
  a.serial = serial;
  a.version = 1;
  a.raised = raised;
  a.peer = std::string("ipv4:127.0.0.1:5\0x", 19);  // bytes kept exactly
  a.at = absl::FromUnixSeconds(at_s);
  a.evidence = "gain=0.236 gain_se=0.012 z=11.3";
  return a;
}

class AlarmsTest : public RegistryTest {
 protected:
  void SetUp() override {
    RegistryTest::SetUp();
    ASSERT_EQ(Put("G1"), 1);
    ASSERT_EQ(Put("G10"), 1);
    ASSERT_EQ(Put("H1"), 1);
  }
};

TEST_P(AlarmsTest, AppendedAlarmsComeBackNewestFirstByPrefix) {
  std::vector<std::int64_t> ids;
  for (const auto& [serial, at] :
       std::vector<std::pair<std::string, int>>{{"G1", 10}, {"H1", 20}, {"G10", 30}, {"G1", 40}}) {
    GYRO_ASSERT_OK_AND_ASSIGN(std::int64_t id, registry_->AppendAlarm(Alarm(serial, true, at)));
    if (!ids.empty()) {
      EXPECT_GT(id, ids.back());
    }
    ids.push_back(id);
  }
  GYRO_ASSERT_OK_AND_ASSIGN(auto g, registry_->ListAlarms("G1", 100));
  ASSERT_THAT(g, SizeIs(3));  // G1, G10, G1
  EXPECT_EQ(g[0].id, ids[3]);
  EXPECT_EQ(g[1].id, ids[2]);
  EXPECT_EQ(g[1].serial, "G10");
  EXPECT_EQ(g[2].id, ids[0]);
  EXPECT_EQ(g[0].peer, Alarm("G1", true, 0).peer);
  EXPECT_EQ(g[0].evidence, "gain=0.236 gain_se=0.012 z=11.3");
  EXPECT_EQ(g[0].at, absl::FromUnixSeconds(40));
  EXPECT_TRUE(g[0].raised);
  EXPECT_EQ(g[0].version, 1);
  GYRO_ASSERT_OK_AND_ASSIGN(auto all, registry_->ListAlarms("", 2));
  ASSERT_THAT(all, SizeIs(2));
  EXPECT_EQ(all[0].id, ids[3]);
  GYRO_ASSERT_OK_AND_ASSIGN(auto none, registry_->ListAlarms("X", 10));
  EXPECT_THAT(none, IsEmpty());
  // A cleared alarm is kept as such.
  ASSERT_THAT(registry_->AppendAlarm(Alarm("H1", false, 50)), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(auto h, registry_->ListAlarms("H1", 10));
  ASSERT_THAT(h, SizeIs(2));
  EXPECT_FALSE(h[0].raised);
}

TEST_P(AlarmsTest, BadArgumentsAreRefusedAndNothingIsWritten) {
  EXPECT_THAT(registry_->AppendAlarm(Alarm("NOPE", true, 1)),
              StatusIs(kNotFound, HasSubstr("\"NOPE\"")));
  EXPECT_THAT(registry_->AppendAlarm(Alarm("bad serial", true, 1)), StatusIs(kInvalid));
  StoredAlarm a = Alarm("G1", true, 1);
  a.version = 0;
  EXPECT_THAT(registry_->AppendAlarm(a), StatusIs(kInvalid));
  a = Alarm("G1", true, 1);
  a.evidence = std::string(5000, 'x');
  EXPECT_THAT(registry_->AppendAlarm(a), StatusIs(kInvalid, HasSubstr("5000")));
  EXPECT_THAT(registry_->ListAlarms("", 0), StatusIs(kInvalid, HasSubstr("0")));
  EXPECT_THAT(registry_->ListAlarms("", 1001), StatusIs(kInvalid, HasSubstr("1001")));
  GYRO_ASSERT_OK_AND_ASSIGN(auto all, registry_->ListAlarms("", 1000));
  EXPECT_THAT(all, IsEmpty());
}

// A registry of schema 3 (before alarms) opens, migrates, and takes alarms.
TEST_P(AlarmsTest, MigratesFromSchemaThree) {
  registry_.reset();
  if (store_.backend() == Backend::kSqlite) {
    store_.Exec("DROP TABLE drift_alarms; PRAGMA user_version = 3");
  } else {
    store_.Exec(
        "DROP TABLE drift_alarms; "
        "UPDATE gyrocomp_meta SET value = '3' WHERE key = 'schema_version'");
  }
  auto reopened = store_.Open();
  ASSERT_THAT(reopened, IsOk());
  registry_ = *std::move(reopened);
  EXPECT_THAT(registry_->GetVersion("G1", 1, false), IsOk());
  ASSERT_THAT(registry_->AppendAlarm(Alarm("G1", true, 1)), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(auto all, registry_->ListAlarms("", 10));
  EXPECT_THAT(all, SizeIs(1));
}

GYRO_REGISTRY_SUITE(AlarmsTest);

}  // namespace
}  // namespace gyrocomp::testing
