// ModelRegistry::Size on both backends: counts follow puts and deletes,
// storage bytes are reported and grow with the models stored.

#include <cstdint>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/registry/registry_test_util.h"

namespace gyrocomp::testing {
namespace {

class RegistrySizeTest : public RegistryTest {};

std::int64_t Part(const RegistrySize& size, const std::string& part) {
  for (const auto& [name, bytes] : size.bytes) {
    if (name == part) return bytes;
  }
  ADD_FAILURE() << "no storage part " << part;
  return -1;
}

TEST_P(RegistrySizeTest, SizeCountsGyrosAndExistingVersions) {
  GYRO_ASSERT_OK_AND_ASSIGN(RegistrySize empty, registry_->Size());
  EXPECT_EQ(empty.gyros, 0);
  EXPECT_EQ(empty.versions, 0);

  ASSERT_EQ(Put("G1"), 1);
  ASSERT_EQ(Put("G1"), 2);
  ASSERT_EQ(Put("G2"), 1);
  ASSERT_THAT(registry_->DeleteVersion("G1", 1), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(RegistrySize size, registry_->Size());
  EXPECT_EQ(size.gyros, 2);
  EXPECT_EQ(size.versions, 2);  // the deleted one is not counted

  // Another instance on the same store (another replica) sees the same.
  GYRO_ASSERT_OK_AND_ASSIGN(auto other, store_.Open());
  GYRO_ASSERT_OK_AND_ASSIGN(RegistrySize seen, other->Size());
  EXPECT_EQ(seen.gyros, 2);
  EXPECT_EQ(seen.versions, 2);
}

TEST_P(RegistrySizeTest, SizeReportsStorageBytesThatGrow) {
  GYRO_ASSERT_OK_AND_ASSIGN(RegistrySize before, registry_->Size());
  const std::int64_t db_before = Part(before, "db");
  EXPECT_GT(db_before, 0);
  if (GetParam() == Backend::kSqlite) {
    ASSERT_EQ(before.bytes.size(), 2u);
    EXPECT_GE(Part(before, "wal"), 0);
  } else {
    ASSERT_EQ(before.bytes.size(), 1u);
  }
  // 2 MB of incompressible-ish model bytes (PostgreSQL compresses TOAST).
  std::string model(2 << 20, '\0');
  std::uint32_t x = 12345;
  for (char& c : model) {
    x = x * 1664525u + 1013904223u;
    c = static_cast<char>(x >> 24);
  }
  ASSERT_EQ(Put("BIG", model), 1);
  GYRO_ASSERT_OK_AND_ASSIGN(RegistrySize after, registry_->Size());
  std::int64_t total_after = 0;
  for (const auto& [name, bytes] : after.bytes) total_after += bytes;
  EXPECT_GE(total_after, db_before + (2 << 20));
}

GYRO_REGISTRY_SUITE(RegistrySizeTest);

}  // namespace
}  // namespace gyrocomp::testing
