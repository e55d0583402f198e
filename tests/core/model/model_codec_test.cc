#include "core/model/model_codec.h"

#include <cstring>
#include <string>

#include "core/base/sha256.h"
#include "core/model/byte_io.h"
#include "core/model/compensator.h"
#include "gtest/gtest.h"
#include "sim/fixtures/models.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::testing::HasSubstr;
using testing::IsOk;
using testing::RandomModel;
using testing::SmoothRecord;
using testing::StatusIs;

TEST(ModelCodecTest, RoundTripIsBitExact) {
  Model model = RandomModel({2, 3}, 3, 42);
  model.serial = "SN 'x'; DROP";
  model.recipe = "robust";
  model.preprocess.average_factor = 10;
  model.sample_period_s = 10.0;
  const std::string bytes = EncodeModel(model);
  GYRO_ASSERT_OK_AND_ASSIGN(Model decoded, DecodeModel(bytes));
  EXPECT_EQ(decoded.serial, model.serial);
  EXPECT_EQ(decoded.recipe, model.recipe);
  EXPECT_EQ(decoded.preprocess.average_factor, 10);
  EXPECT_EQ(decoded.sample_period_s, 10.0);
  ASSERT_EQ(decoded.ensemble.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(decoded.ensemble[k].layer_sizes(), model.ensemble[k].layer_sizes());
    ASSERT_EQ(decoded.ensemble[k].params().size(), model.ensemble[k].params().size());
    EXPECT_EQ(std::memcmp(decoded.ensemble[k].params().data(), model.ensemble[k].params().data(),
                          sizeof(double) * model.ensemble[k].params().size()),
              0);
  }
  EXPECT_EQ(EncodeModel(decoded), bytes);
  const Record rec = SmoothRecord(500);
  EXPECT_EQ(CompensateRecord(decoded, rec).compensated_bias_hz,
            CompensateRecord(model, rec).compensated_bias_hz);
}

TEST(ModelCodecTest, EveryTruncationIsDataLoss) {
  const std::string bytes = EncodeModel(RandomModel({5}, 1, 1));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THAT(DecodeModel(std::string_view(bytes).substr(0, n)),
                StatusIs(absl::StatusCode::kDataLoss))
        << "length " << n;
  }
}

TEST(ModelCodecTest, EverySingleBitFlipIsRejected) {
  const std::string bytes = EncodeModel(RandomModel({5}, 2, 1));
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string corrupt = bytes;
    corrupt[i] = static_cast<char>(corrupt[i] ^ 0x10);
    auto decoded = DecodeModel(corrupt);
    ASSERT_FALSE(decoded.ok()) << "byte " << i;
    EXPECT_TRUE(decoded.status().code() == absl::StatusCode::kDataLoss) << decoded.status();
  }
}

TEST(ModelCodecTest, TrailingBytesAreRejected) {
  EXPECT_THAT(DecodeModel(EncodeModel(RandomModel({5}, 1, 1)) + "x"),
              StatusIs(absl::StatusCode::kDataLoss, HasSubstr("payload")));
}

TEST(ModelCodecTest, UnknownVersionIsFailedPrecondition) {
  // Re-encode with a future version and a valid checksum: the version check
  // must speak, not the checksum.
  std::string bytes = EncodeModel(RandomModel({5}, 1, 1));
  std::string body = bytes.substr(0, bytes.size() - 32);
  body[8] = 99;
  const std::string digest = Sha256(body);
  EXPECT_THAT(DecodeModel(body + digest),
              StatusIs(absl::StatusCode::kFailedPrecondition, HasSubstr("version 99")));
}

TEST(ModelCodecTest, HopTrackingRoundTripsAsVersion2) {
  const Model model = testing::HopModel({5}, 2, 4);
  const std::string bytes = EncodeModel(model);
  EXPECT_EQ(bytes[8], 2);  // the u32 version after the 8-byte magic
  auto decoded = DecodeModel(bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_EQ(decoded->hops.rule.jump_threshold, model.hops.rule.jump_threshold);
  EXPECT_EQ(decoded->hops.rule.settle_ratio, model.hops.rule.settle_ratio);
  EXPECT_EQ(decoded->hops.tolerance, model.hops.tolerance);
  EXPECT_EQ(decoded->hops.levels, model.hops.levels);
  EXPECT_EQ(decoded->mode_offset, model.mode_offset);
  EXPECT_EQ(decoded->mode_slope, model.mode_slope);
  EXPECT_EQ(EncodeModel(*decoded), bytes);
  const Record rec = testing::HoppingRecord(800);
  EXPECT_EQ(CompensateRecord(*decoded, rec).predicted_drift_hz,
            CompensateRecord(model, rec).predicted_drift_hz);
  for (std::size_t n = 0; n < bytes.size(); n += 7) {
    EXPECT_THAT(DecodeModel(std::string_view(bytes).substr(0, n)),
                StatusIs(absl::StatusCode::kDataLoss));
  }
}

// A model without hop tracking keeps the version 1 bytes older builds read.
TEST(ModelCodecTest, ModelWithoutHopsIsVersion1) {
  EXPECT_EQ(EncodeModel(RandomModel({5}, 1, 1))[8], 1);
}

// A confidence scale makes version 3, with or without hop tracking.
TEST(ModelCodecTest, ConfidenceRoundTripsAsVersion3) {
  for (bool hops : {false, true}) {
    Model model = hops ? testing::HopModel({5}, 3, 4) : RandomModel({5}, 3, 4);
    model.confidence_scale = 1.75;
    const std::string bytes = EncodeModel(model);
    EXPECT_EQ(bytes[8], 3) << hops;
    auto decoded = DecodeModel(bytes);
    ASSERT_TRUE(decoded.ok()) << decoded.status();
    EXPECT_EQ(decoded->confidence_scale, 1.75);
    EXPECT_EQ(decoded->hops.enabled(), hops);
    EXPECT_EQ(decoded->hops.levels, model.hops.levels);
    EXPECT_EQ(decoded->mode_offset, model.mode_offset);
    EXPECT_EQ(EncodeModel(*decoded), bytes);
    for (std::size_t n = 0; n < bytes.size(); n += 5) {
      EXPECT_THAT(DecodeModel(std::string_view(bytes).substr(0, n)),
                  StatusIs(absl::StatusCode::kDataLoss));
    }
  }
}

TEST(ModelCodecTest, GarbageIsDataLoss) {
  EXPECT_THAT(DecodeModel(""), StatusIs(absl::StatusCode::kDataLoss));
  EXPECT_THAT(DecodeModel(std::string(1000, '\xff')),
              StatusIs(absl::StatusCode::kDataLoss, HasSubstr("magic")));
}

}  // namespace
}  // namespace gyrocomp
