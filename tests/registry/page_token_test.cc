#include "registry/page_token.h"

#include <cstdint>
#include <limits>
#include <string>

#include "absl/strings/escaping.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::registry_internal {
namespace {

using ::gyrocomp::testing::StatusIs;

constexpr auto kInvalid = absl::StatusCode::kInvalidArgument;

TEST(PageTokenTest, GyroTokenRoundTrips) {
  const std::string serial = "G4-'\";--/+=";
  const std::string token = EncodeGyroPageToken(serial);
  EXPECT_EQ(token.find(serial), std::string::npos);  // opaque
  auto decoded = DecodeGyroPageToken(token);
  ASSERT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_EQ(*decoded, serial);
}

TEST(PageTokenTest, EmptyTokensStartAtTheBeginning) {
  auto gyro = DecodeGyroPageToken("");
  ASSERT_TRUE(gyro.ok());
  EXPECT_EQ(*gyro, "");
  auto model = DecodeModelPageToken("", "G1");
  ASSERT_TRUE(model.ok());
  EXPECT_EQ(*model, std::numeric_limits<std::int64_t>::max());
}

TEST(PageTokenTest, ModelTokenRoundTripsAndIsBoundToItsSerial) {
  const std::string token = EncodeModelPageToken("G:1", 17);
  auto decoded = DecodeModelPageToken(token, "G:1");
  ASSERT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_EQ(*decoded, 17);
  EXPECT_THAT(DecodeModelPageToken(token, "G:2"), StatusIs(kInvalid));
}

TEST(PageTokenTest, RejectsMalformedTokens) {
  EXPECT_THAT(DecodeGyroPageToken("!!not base64!!"), StatusIs(kInvalid));
  EXPECT_THAT(DecodeModelPageToken("!!not base64!!", "G1"), StatusIs(kInvalid));
  // A token of the other listing.
  EXPECT_THAT(DecodeGyroPageToken(EncodeModelPageToken("G1", 3)), StatusIs(kInvalid));
  EXPECT_THAT(DecodeModelPageToken(EncodeGyroPageToken("G1"), "G1"), StatusIs(kInvalid));
  // Right prefix, broken key.
  EXPECT_THAT(DecodeModelPageToken(absl::WebSafeBase64Escape("m1:x:G1"), "G1"), StatusIs(kInvalid));
  EXPECT_THAT(DecodeModelPageToken(absl::WebSafeBase64Escape("m1:0:G1"), "G1"), StatusIs(kInvalid));
  EXPECT_THAT(DecodeModelPageToken(absl::WebSafeBase64Escape("m1:5"), "G1"), StatusIs(kInvalid));
  EXPECT_THAT(DecodeGyroPageToken(absl::WebSafeBase64Escape("g1:a b")), StatusIs(kInvalid));
  EXPECT_THAT(DecodeGyroPageToken(absl::WebSafeBase64Escape("g1:")), StatusIs(kInvalid));
}

TEST(PageTokenTest, PageSizeDefaultsAndClamps) {
  EXPECT_EQ(*EffectivePageSize(PageRequest{0, ""}), kDefaultPageSize);
  EXPECT_EQ(*EffectivePageSize(PageRequest{7, ""}), 7);
  EXPECT_EQ(*EffectivePageSize(PageRequest{5000, ""}), kMaxPageSize);
  EXPECT_THAT(EffectivePageSize(PageRequest{-1, ""}), StatusIs(kInvalid));
}

}  // namespace
}  // namespace gyrocomp::registry_internal
