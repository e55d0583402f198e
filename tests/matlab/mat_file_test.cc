#include "matlab/mat_file.h"

#include <matio.h>

#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"
#include "tests/testutil/temp_dir.h"

namespace gyrocomp::matlab {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

// The file read back through matio: one variable at a time.
class MatReader {
 public:
  explicit MatReader(const std::string& path) : mat_(Mat_Open(path.c_str(), MAT_ACC_RDONLY)) {}
  ~MatReader() {
    if (mat_ != nullptr) Mat_Close(mat_);
  }
  bool ok() const { return mat_ != nullptr; }
  std::unique_ptr<matvar_t, void (*)(matvar_t*)> Read(const std::string& name) {
    return {Mat_VarRead(mat_, name.c_str()), Mat_VarFree};
  }

 private:
  mat_t* mat_;
};

double At(const matvar_t* v, std::size_t i) { return static_cast<const double*>(v->data)[i]; }

TEST(MatFileTest, WritesEveryKindAsMatioReadsIt) {
  testing::TempDir dir;
  const std::string path = dir.File("out.mat");
  const double tiny = std::numeric_limits<double>::denorm_min();
  MatValue vars =
      MatValue::Struct()
          .Set("m", MatValue::Matrix({1, 2, 3, 4, 5, 0.1 + 0.2}, 2, 3))
          .Set("s", MatValue::Struct()
                        .Set("name", MatValue::Text("G-1"))
                        .Set("flag", MatValue::Logical(true))
                        .Set("x", MatValue::Scalar(tiny))
                        .Set("none", MatValue::Empty()))
          .Set("a", MatValue::StructArray({MatValue::Struct().Set("p", MatValue::Scalar(1)),
                                           MatValue::Struct().Set("q", MatValue::Scalar(2))}))
          .Set("c", MatValue::Cell({MatValue::Text("one"), MatValue::Column({1, 2})}));
  ASSERT_THAT(WriteMatFile(path, vars), IsOk());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  MatReader reader(path);
  ASSERT_TRUE(reader.ok());
  auto m = reader.Read("m");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->class_type, MAT_C_DOUBLE);
  EXPECT_EQ(m->dims[0], 2u);
  EXPECT_EQ(m->dims[1], 3u);
  EXPECT_EQ(At(m.get(), 5), 0.1 + 0.2);  // bit for bit

  auto s = reader.Read("s");
  ASSERT_NE(s, nullptr);
  ASSERT_EQ(s->class_type, MAT_C_STRUCT);
  ASSERT_EQ(Mat_VarGetNumberOfFields(s.get()), 4u);
  EXPECT_STREQ(Mat_VarGetStructFieldnames(s.get())[0], "name");  // in order set
  matvar_t* name = Mat_VarGetStructFieldByName(s.get(), "name", 0);
  ASSERT_EQ(name->class_type, MAT_C_CHAR);
  EXPECT_EQ(std::string(static_cast<const char*>(name->data), name->dims[1]), "G-1");
  matvar_t* flag = Mat_VarGetStructFieldByName(s.get(), "flag", 0);
  EXPECT_TRUE(flag->isLogical);
  EXPECT_EQ(At(Mat_VarGetStructFieldByName(s.get(), "x", 0), 0), tiny);
  EXPECT_EQ(Mat_VarGetStructFieldByName(s.get(), "none", 0)->dims[0], 0u);

  // A struct array: each element gets every field, [] where it had none.
  auto a = reader.Read("a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->dims[0], 2u);
  ASSERT_EQ(Mat_VarGetNumberOfFields(a.get()), 2u);
  EXPECT_EQ(At(Mat_VarGetStructFieldByName(a.get(), "q", 1), 0), 2.0);
  EXPECT_EQ(Mat_VarGetStructFieldByName(a.get(), "q", 0)->dims[0], 0u);

  auto c = reader.Read("c");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->class_type, MAT_C_CELL);
  EXPECT_EQ(c->dims[0], 2u);
  EXPECT_EQ(At(Mat_VarGetCell(c.get(), 1), 1), 2.0);
}

TEST(MatFileTest, ABadNameIsRefusedAndNothingWritten) {
  testing::TempDir dir;
  const std::string path = dir.File("bad.mat");
  MatValue vars = MatValue::Struct().Set(
      "model", MatValue::Struct().Set("ok", MatValue::Scalar(1)).Set("2x", MatValue::Scalar(2)));
  EXPECT_THAT(WriteMatFile(path, vars),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       ::testing::AllOf(HasSubstr("bad.mat"), HasSubstr("model.2x"))));
  EXPECT_THAT(WriteMatFile(path, MatValue::Scalar(1)),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(MatFileTest, AMissingDirectoryIsPermissionDenied) {
  testing::TempDir dir;
  const std::string path = dir.File("no/such/dir/out.mat");
  EXPECT_THAT(WriteMatFile(path, MatValue::Struct().Set("x", MatValue::Scalar(1))),
              StatusIs(absl::StatusCode::kPermissionDenied, HasSubstr(path)));
}

TEST(MatNameTest, ValidAndMadeValid) {
  EXPECT_TRUE(IsMatName("adev_before_hz"));
  EXPECT_FALSE(IsMatName("_x"));
  EXPECT_FALSE(IsMatName("a-b"));
  EXPECT_FALSE(IsMatName(std::string(64, 'a')));
  EXPECT_EQ(ToMatName("a-b"), "a_b");
  EXPECT_EQ(ToMatName("10s"), "x10s");
  EXPECT_EQ(ToMatName(""), "x");
  EXPECT_TRUE(IsMatName(ToMatName(std::string(80, 'z'))));
}

}  // namespace
}  // namespace gyrocomp::matlab
