// PutVersion / GetVersion, on both backends.

#include <cstdint>
#include <memory>
#include <string>

#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "registry/sqlite_registry.h"
#include "tests/registry/registry_test_util.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;

// 1 MiB in which every byte value 0..255 occurs (4096 times each).
std::string AllByteValuesBlob() {
  std::string blob(1 << 20, '\0');
  for (std::size_t i = 0; i < blob.size(); ++i) {
    blob[i] = static_cast<char>((i * 7 + i / 256) & 0xFF);
  }
  return blob;
}

TEST_P(RegistryTest, PutThenGetRoundTripsEveryField) {
  NewModelVersion v = MakeVersion("G4-0001", AllByteValuesBlob());
  v.recipe = "lstm-small";
  v.report_json = R"({"std_ratio": 0.31, "text": "\u00e9"})";
  v.data_fingerprint = "9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08";
  v.station = "station-7";
  v.notes = std::string("multi\nline\tnotes with a NUL \0 inside", 36);
  v.parent_version = 4;
  const absl::Time before = absl::Now() - absl::Seconds(1);

  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo put, registry_->PutVersion(v));
  EXPECT_EQ(put.serial, "G4-0001");
  EXPECT_EQ(put.version, 1);
  EXPECT_EQ(put.model_size_bytes, 1 << 20);
  EXPECT_GE(put.created_at, before);
  EXPECT_LE(put.created_at, absl::Now() + absl::Seconds(1));

  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel got, registry_->GetVersion("G4-0001", 1, true));
  EXPECT_EQ(got.model_bytes, v.model_bytes);
  EXPECT_EQ(got.info.serial, "G4-0001");
  EXPECT_EQ(got.info.version, 1);
  EXPECT_EQ(got.info.recipe, v.recipe);
  EXPECT_EQ(got.info.report_json, v.report_json);
  EXPECT_EQ(got.info.data_fingerprint, v.data_fingerprint);
  EXPECT_EQ(got.info.station, v.station);
  EXPECT_EQ(got.info.notes, v.notes);
  EXPECT_EQ(got.info.parent_version, 4);
  EXPECT_EQ(got.info.created_at, put.created_at);
  EXPECT_EQ(got.info.model_size_bytes, 1 << 20);
}

TEST_P(RegistryTest, GetWithoutModelLeavesBytesEmpty) {
  ASSERT_EQ(Put("G1", "abc"), 1);
  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel got, registry_->GetVersion("G1", 1, false));
  EXPECT_THAT(got.model_bytes, IsEmpty());
  EXPECT_EQ(got.info.model_size_bytes, 3);
  EXPECT_EQ(got.info.parent_version, std::nullopt);
}

TEST_P(RegistryTest, VersionsAreConsecutivePerSerial) {
  EXPECT_EQ(Put("A"), 1);
  EXPECT_EQ(Put("A"), 2);
  EXPECT_EQ(Put("B"), 1);
  EXPECT_EQ(Put("A"), 3);
  EXPECT_EQ(Put("B"), 2);
}

TEST_P(RegistryTest, GetUnknownNamesSerialOrVersion) {
  EXPECT_THAT(registry_->GetVersion("NOPE", 1, false),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("\"NOPE\"")));
  ASSERT_EQ(Put("G1"), 1);
  EXPECT_THAT(registry_->GetVersion("G1", 2, true),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("\"G1\" has no version 2")));
  EXPECT_THAT(registry_->GetVersion("G1", 0, true), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST_P(RegistryTest, InvalidSerialsAreRejectedEverywhere) {
  const std::string bad[] = {"", "G4 0001", "G4\x01", std::string(65, 'x'), "tab\there"};
  for (const std::string& serial : bad) {
    SCOPED_TRACE(serial);
    EXPECT_THAT(registry_->PutVersion(MakeVersion(serial)),
                StatusIs(absl::StatusCode::kInvalidArgument));
    EXPECT_THAT(registry_->GetVersion(serial, 1, false),
                StatusIs(absl::StatusCode::kInvalidArgument));
    EXPECT_THAT(registry_->Resolve(serial, "latest"), StatusIs(absl::StatusCode::kInvalidArgument));
    EXPECT_THAT(registry_->ListModels(serial, {}), StatusIs(absl::StatusCode::kInvalidArgument));
    EXPECT_THAT(registry_->SetAlias(serial, "prod", 1, std::nullopt, "me"),
                StatusIs(absl::StatusCode::kInvalidArgument));
    EXPECT_THAT(registry_->ListAliases(serial), StatusIs(absl::StatusCode::kInvalidArgument));
    EXPECT_THAT(registry_->AliasHistory(serial, ""), StatusIs(absl::StatusCode::kInvalidArgument));
    EXPECT_THAT(registry_->DeleteVersion(serial, 1), StatusIs(absl::StatusCode::kInvalidArgument));
  }
  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> gyros, registry_->ListGyros({}));
  EXPECT_THAT(gyros.items, IsEmpty());
}

TEST_P(RegistryTest, RejectsEmptyModelAndBadParent) {
  EXPECT_THAT(registry_->PutVersion(MakeVersion("G1", "")),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("model_bytes")));
  NewModelVersion v = MakeVersion("G1");
  v.parent_version = 0;
  EXPECT_THAT(registry_->PutVersion(v),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("parent_version")));
}

TEST_P(RegistryTest, SqlMetacharactersAreStoredVerbatim) {
  const std::string hostile = "'; DROP TABLE gyros; --";
  // Serials cannot hold spaces, so the serial keeps every other metacharacter.
  const std::string serial = "';DROP_TABLE_gyros;--\"%_\\";
  NewModelVersion v = MakeVersion(serial, hostile);
  v.notes = hostile;
  v.recipe = hostile;
  v.station = "\"); DELETE FROM model_versions; --";
  v.actor = hostile;
  v.set_alias = "a--b";
  GYRO_ASSERT_OK_AND_ASSIGN(ModelVersionInfo put, registry_->PutVersion(v));
  EXPECT_EQ(put.version, 1);
  // A second gyro whose name is a LIKE pattern that would match the first.
  ASSERT_EQ(Put("%"), 1);

  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel got, registry_->GetVersion(serial, 1, true));
  EXPECT_EQ(got.info.serial, serial);
  EXPECT_EQ(got.info.notes, hostile);
  EXPECT_EQ(got.info.recipe, hostile);
  EXPECT_EQ(got.info.station, v.station);
  EXPECT_EQ(got.model_bytes, hostile);
  GYRO_ASSERT_OK_AND_ASSIGN(auto history, registry_->AliasHistory(serial, ""));
  ASSERT_EQ(history.size(), 1u);
  EXPECT_EQ(history[0].actor, hostile);
  EXPECT_EQ(history[0].alias, "a--b");

  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> gyros, registry_->ListGyros({}));
  ASSERT_EQ(gyros.items.size(), 2u);
  EXPECT_EQ(gyros.items[0].serial, "%");
  EXPECT_EQ(gyros.items[1].serial, serial);
  EXPECT_EQ(gyros.items[0].num_versions, 1);
  EXPECT_EQ(gyros.items[1].num_versions, 1);
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

TEST_P(RegistryTest, PutWithInvalidAliasLeavesNothingBehind) {
  NewModelVersion v = MakeVersion("G1");
  v.set_alias = "latest";
  EXPECT_THAT(registry_->PutVersion(v), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(registry_->Resolve("G1", "latest"),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("\"G1\"")));
  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> gyros, registry_->ListGyros({}));
  EXPECT_THAT(gyros.items, IsEmpty());
}

// A failure deep inside the transaction (after the gyro, the version and the
// alias rows were written) rolls all of it back, counter included.
TEST_P(RegistryTest, PutFailingMidTransactionRollsBackEverything) {
  store_.RefuseHistoryInserts(true);
  NewModelVersion v = MakeVersion("G1");
  v.set_alias = "production";
  EXPECT_THAT(registry_->PutVersion(v),
              StatusIs(absl::StatusCode::kFailedPrecondition, HasSubstr("history refused")));
  GYRO_ASSERT_OK_AND_ASSIGN(Page<GyroInfo> gyros, registry_->ListGyros({}));
  EXPECT_THAT(gyros.items, IsEmpty());
  EXPECT_EQ(store_.CountRows("model_versions"), 0);
  EXPECT_EQ(store_.CountRows("aliases"), 0);
  store_.RefuseHistoryInserts(false);
  EXPECT_EQ(Put("G1"), 1);  // number 1 was not consumed
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

TEST_P(RegistryTest, ReopenedRegistryKeepsEverything) {
  ASSERT_EQ(Put("G1", "first"), 1);
  ASSERT_EQ(Put("G1", "second"), 2);
  ASSERT_THAT(registry_->SetAlias("G1", "production", 1, 0, "me"), IsOk());
  ASSERT_THAT(registry_->DeleteVersion("G1", 2), IsOk());
  registry_.reset();

  GYRO_ASSERT_OK_AND_ASSIGN(auto reopened, store_.Open());
  GYRO_ASSERT_OK_AND_ASSIGN(StoredModel got, reopened->GetVersion("G1", 1, true));
  EXPECT_EQ(got.model_bytes, "first");
  GYRO_ASSERT_OK_AND_ASSIGN(std::int64_t production, reopened->Resolve("G1", "production"));
  EXPECT_EQ(production, 1);
  auto put = reopened->PutVersion(MakeVersion("G1"));
  ASSERT_TRUE(put.ok()) << put.status();
  EXPECT_EQ(put->version, 3);  // the deleted 2 stays retired across reopen
  EXPECT_THAT(reopened->CheckIntegrity(), IsOk());
}

TEST_P(RegistryTest, IntegrityCheckPassesOnHealthyStore) {
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
  ASSERT_EQ(Put("G1"), 1);
  ASSERT_THAT(registry_->SetAlias("G1", "prod", 1, 0, "me"), IsOk());
  EXPECT_THAT(registry_->CheckIntegrity(), IsOk());
}

GYRO_REGISTRY_SUITE(RegistryTest);

}  // namespace
}  // namespace gyrocomp::testing
