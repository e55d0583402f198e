#include "core/model/export_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

ExportedModel Sample() {
  ExportedModel m;
  m.serial = "GYRO-7';--";
  m.version = 4;
  m.recipe = "ensemble";
  m.report_json = R"({"train_rmse_hz":0.0003})";
  m.data_fingerprint = std::string(64, 'a');
  m.station = "bench-2";
  m.notes = "notes with \"quotes\", newlines\nand bytes \x01\x7f";
  m.parent_version = 3;
  m.created_at = absl::FromUnixMicros(1765660000123456);
  m.model_bytes = std::string("GYROMDL\0payload\xff\x00", 17);
  return m;
}

TEST(ExportFileTest, RoundTrip) {
  const ExportedModel m = Sample();
  GYRO_ASSERT_OK_AND_ASSIGN(ExportedModel back, DecodeExportFile(EncodeExportFile(m)));
  EXPECT_EQ(back.serial, m.serial);
  EXPECT_EQ(back.version, 4);
  EXPECT_EQ(back.recipe, m.recipe);
  EXPECT_EQ(back.report_json, m.report_json);
  EXPECT_EQ(back.data_fingerprint, m.data_fingerprint);
  EXPECT_EQ(back.station, m.station);
  EXPECT_EQ(back.notes, m.notes);
  EXPECT_EQ(back.parent_version, 3);
  EXPECT_EQ(back.created_at, m.created_at);
  EXPECT_EQ(back.model_bytes, m.model_bytes);
  ExportedModel orphan = m;
  orphan.parent_version.reset();
  GYRO_ASSERT_OK_AND_ASSIGN(ExportedModel orphan_back, DecodeExportFile(EncodeExportFile(orphan)));
  EXPECT_FALSE(orphan_back.parent_version.has_value());
}

// Files without a scale factor are what writers before it produced (the key
// is left out), and load with none; a scale factor round-trips exactly.
TEST(ExportFileTest, ScaleFactorIsOptionalAndExact) {
  const ExportedModel plain = Sample();
  const std::string old_style = EncodeExportFile(plain);
  EXPECT_THAT(old_style, ::testing::Not(HasSubstr("scale_factor")));
  GYRO_ASSERT_OK_AND_ASSIGN(ExportedModel back, DecodeExportFile(old_style));
  EXPECT_FALSE(back.scale_factor_hz_per_deg_per_h.has_value());

  for (double s : {2.0, 1.0 / 3.0, 0.1 + 0.2, 6.25e-7}) {
    ExportedModel with = Sample();
    with.scale_factor_hz_per_deg_per_h = s;
    GYRO_ASSERT_OK_AND_ASSIGN(ExportedModel got, DecodeExportFile(EncodeExportFile(with)));
    ASSERT_TRUE(got.scale_factor_hz_per_deg_per_h.has_value());
    EXPECT_EQ(*got.scale_factor_hz_per_deg_per_h, s);
  }
  ExportedModel bad = Sample();
  bad.scale_factor_hz_per_deg_per_h = -1.0;
  EXPECT_THAT(DecodeExportFile(EncodeExportFile(bad)),
              StatusIs(absl::StatusCode::kDataLoss, HasSubstr("scale_factor")));
}

TEST(ExportFileTest, IsSelfDescribing) {
  const std::string file = EncodeExportFile(Sample());
  EXPECT_EQ(file.substr(0, 7), "GYROEXP");
  EXPECT_THAT(file, HasSubstr("\"format\": \"gyrocomp-model-export\""));
  EXPECT_THAT(file, HasSubstr("\"model_sha256\""));
}

TEST(ExportFileTest, EveryFlippedByteIsDetected) {
  const std::string file = EncodeExportFile(Sample());
  for (std::size_t i = 0; i < file.size(); ++i) {
    std::string bad = file;
    bad[i] ^= 0x01;
    EXPECT_FALSE(DecodeExportFile(bad).ok()) << "byte " << i;
  }
}

TEST(ExportFileTest, CorruptionIsDataLoss) {
  const std::string file = EncodeExportFile(Sample());
  EXPECT_THAT(DecodeExportFile(""), StatusIs(absl::StatusCode::kDataLoss));
  EXPECT_THAT(DecodeExportFile(file.substr(0, file.size() - 1)),
              StatusIs(absl::StatusCode::kDataLoss));
  std::string magic = file;
  magic[0] = 'X';
  EXPECT_THAT(DecodeExportFile(magic), StatusIs(absl::StatusCode::kDataLoss, HasSubstr("magic")));
  std::string body = file;
  body[file.size() / 2] ^= 0x40;
  EXPECT_THAT(DecodeExportFile(body), StatusIs(absl::StatusCode::kDataLoss, HasSubstr("checksum")));
}

TEST(ExportFileTest, FileNameIsSafe) {
  EXPECT_EQ(ExportFileName("GYRO-7", 3), "GYRO-7_v3.gyroexp");
  EXPECT_EQ(ExportFileName("../a/b';x", 12), ".._a_b__x_v12.gyroexp");
}

}  // namespace
}  // namespace gyrocomp
