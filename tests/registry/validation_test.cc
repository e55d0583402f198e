#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "registry/model_registry.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

constexpr auto kInvalid = absl::StatusCode::kInvalidArgument;

TEST(ValidateSerialTest, AcceptsPrintableAsciiUpTo64Bytes) {
  EXPECT_THAT(ValidateSerial("G4-0001"), IsOk());
  EXPECT_THAT(ValidateSerial("x"), IsOk());
  EXPECT_THAT(ValidateSerial(std::string(64, 'S')), IsOk());
  EXPECT_THAT(ValidateSerial("'; DROP TABLE gyros; --"), StatusIs(kInvalid));
  EXPECT_THAT(ValidateSerial("';DROP_TABLE_gyros;--\"!~"), IsOk());
}

TEST(ValidateSerialTest, RejectsEmpty) {
  EXPECT_THAT(ValidateSerial(""), StatusIs(kInvalid, HasSubstr("empty")));
}

TEST(ValidateSerialTest, RejectsMoreThan64Bytes) {
  EXPECT_THAT(ValidateSerial(std::string(65, 'S')), StatusIs(kInvalid, HasSubstr("65 bytes")));
}

TEST(ValidateSerialTest, RejectsSpaceAndControlAndNonAscii) {
  EXPECT_THAT(ValidateSerial("G4 0001"), StatusIs(kInvalid, HasSubstr("byte 2 is 0x20")));
  EXPECT_THAT(ValidateSerial("G4\n0001"), StatusIs(kInvalid, HasSubstr("0x0A")));
  EXPECT_THAT(ValidateSerial(std::string("G4\0", 3)), StatusIs(kInvalid, HasSubstr("0x00")));
  EXPECT_THAT(ValidateSerial("G4\x7F"), StatusIs(kInvalid));
  EXPECT_THAT(ValidateSerial("G4\xC3\xA9"), StatusIs(kInvalid));
}

TEST(ValidateSerialTest, ErrorMessageEscapesControlCharacters) {
  const absl::Status s = ValidateSerial("a\x1b[2Jb");
  EXPECT_THAT(s, StatusIs(kInvalid));
  EXPECT_EQ(std::string(s.message()).find('\x1b'), std::string::npos);
}

TEST(ValidateAliasTest, AcceptsNames) {
  EXPECT_THAT(ValidateAlias("production"), IsOk());
  EXPECT_THAT(ValidateAlias("candidate-2.rc_1"), IsOk());
  EXPECT_THAT(ValidateAlias("P"), IsOk());
  EXPECT_THAT(ValidateAlias("v2"), IsOk());
  EXPECT_THAT(ValidateAlias(std::string(64, 'a')), IsOk());
}

TEST(ValidateAliasTest, RejectsSelectorsAndBadNames) {
  EXPECT_THAT(ValidateAlias(""), StatusIs(kInvalid, HasSubstr("empty")));
  EXPECT_THAT(ValidateAlias("latest"), StatusIs(kInvalid, HasSubstr("reserved")));
  EXPECT_THAT(ValidateAlias("42"), StatusIs(kInvalid, HasSubstr("letter")));
  EXPECT_THAT(ValidateAlias("_x"), StatusIs(kInvalid, HasSubstr("letter")));
  EXPECT_THAT(ValidateAlias("prod uction"), StatusIs(kInvalid, HasSubstr("0x20")));
  EXPECT_THAT(ValidateAlias("prod'--"), StatusIs(kInvalid, HasSubstr("0x27")));
  EXPECT_THAT(ValidateAlias(std::string(65, 'a')), StatusIs(kInvalid, HasSubstr("65 bytes")));
}

}  // namespace
}  // namespace gyrocomp
