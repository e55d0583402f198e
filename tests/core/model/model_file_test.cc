#include "core/model/model_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/model/model_codec.h"
#include "sim/fixtures/models.h"
#include "tests/testutil/status_matchers.h"
#include "tests/testutil/temp_dir.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

Model Trained() {
  Model m = testing::RandomModel({2, 3}, 3, 42);
  m.serial = "GYRO-F1";
  m.recipe = "oe";
  return m;
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// What `gyrocomp fit` writes: the export layout with the model's serial and
// recipe, version 0, and the report; it loads back to the same model bytes.
TEST(ModelFileTest, OfflineFileRoundTripsThroughTheExportLayout) {
  testing::TempDir dir;
  const Model model = Trained();
  const ExportedModel file = OfflineModelFile(model, R"({"recipe":"oe"})", std::string(64, 'f'),
                                              absl::FromUnixSeconds(1765660000));
  const std::string path = dir.File("m.gyroexp");
  ASSERT_THAT(SaveModelFile(path, file), IsOk());
  std::ifstream in(path, std::ios::binary);
  std::string magic(8, '\0');
  in.read(magic.data(), 8);
  EXPECT_EQ(magic, std::string("GYROEXP\0", 8));

  GYRO_ASSERT_OK_AND_ASSIGN(ModelFile back, LoadModelFile(path));
  EXPECT_EQ(back.file.serial, "GYRO-F1");
  EXPECT_EQ(back.file.recipe, "oe");
  EXPECT_EQ(back.file.version, 0);
  EXPECT_EQ(back.file.report_json, R"({"recipe":"oe"})");
  EXPECT_EQ(back.file.data_fingerprint, std::string(64, 'f'));
  EXPECT_EQ(back.file.created_at, absl::FromUnixSeconds(1765660000));
  EXPECT_EQ(back.file.model_bytes, EncodeModel(model));
  EXPECT_EQ(EncodeModel(back.model), EncodeModel(model));
}

// Bare model-codec files (what `fit` wrote before) still load, as a file of
// the model's serial and recipe with no registry metadata.
TEST(ModelFileTest, BareModelFilesStillLoad) {
  testing::TempDir dir;
  const Model model = Trained();
  const std::string path = dir.File("old.gcm");
  WriteBytes(path, EncodeModel(model));
  GYRO_ASSERT_OK_AND_ASSIGN(ModelFile back, LoadModelFile(path));
  EXPECT_EQ(back.file.serial, "GYRO-F1");
  EXPECT_EQ(back.file.recipe, "oe");
  EXPECT_EQ(back.file.version, 0);
  EXPECT_TRUE(back.file.report_json.empty());
  EXPECT_EQ(back.file.model_bytes, EncodeModel(model));
  EXPECT_EQ(EncodeModel(back.model), EncodeModel(model));
}

TEST(ModelFileTest, CorruptFilesAreDataLossNamingThePath) {
  testing::TempDir dir;
  const std::string bare = EncodeModel(Trained());
  std::string flipped = bare;
  flipped[bare.size() / 2] ^= 0x40;
  EXPECT_THAT(DecodeModelFile(flipped), StatusIs(absl::StatusCode::kDataLoss));
  EXPECT_THAT(DecodeModelFile("hello"), StatusIs(absl::StatusCode::kDataLoss));

  // A well-framed export file whose model bytes are not a model.
  ExportedModel junk = OfflineModelFile(Trained(), "{}", "", absl::UnixEpoch());
  junk.model_bytes = "GYROMDL\0 not a model";
  EXPECT_THAT(DecodeModelFile(EncodeExportFile(junk)),
              StatusIs(absl::StatusCode::kDataLoss, HasSubstr("model does not decode")));

  const std::string path = dir.File("bad.gyroexp");
  WriteBytes(path, flipped);
  EXPECT_THAT(LoadModelFile(path), StatusIs(absl::StatusCode::kDataLoss, HasSubstr(path)));
  EXPECT_THAT(LoadModelFile(dir.File("missing.gyroexp")),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("missing.gyroexp")));
}

}  // namespace
}  // namespace gyrocomp
