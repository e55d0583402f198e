#include "core/train/dataset.h"

#include <limits>

#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

TEST(DatasetTest, CreateKeepsColumnsAndTargets) {
  Eigen::MatrixXd x(3, 2);
  x << 1, 2, 3, 4, 5, 6;
  Eigen::VectorXd y(2);
  y << 7, 8;
  GYRO_ASSERT_OK_AND_ASSIGN(Dataset d, Dataset::Create(x, y));
  EXPECT_EQ(d.num_samples(), 2);
  EXPECT_FALSE(d.empty());
  EXPECT_EQ(d.x, x);
  EXPECT_EQ(d.y, y);
}

TEST(DatasetTest, CreateRejectsMismatchAndNonFinite) {
  EXPECT_THAT(Dataset::Create(Eigen::MatrixXd::Zero(3, 4), Eigen::VectorXd::Zero(5)),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("4 input columns")));
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(3, 4);
  x(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(Dataset::Create(x, Eigen::VectorXd::Zero(4)),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 2")));
  Eigen::VectorXd y = Eigen::VectorXd::Zero(4);
  y[3] = std::numeric_limits<double>::infinity();
  EXPECT_THAT(Dataset::Create(Eigen::MatrixXd::Zero(3, 4), y),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 3")));
}

TEST(DatasetTest, EmptyIsValid) {
  GYRO_ASSERT_OK_AND_ASSIGN(Dataset d, Dataset::Create(Eigen::MatrixXd(3, 0), Eigen::VectorXd(0)));
  EXPECT_TRUE(d.empty());
}

TEST(DatasetTest, FromFeaturesMapsColumnMajorFeatureVectors) {
  FeatureSet f;
  f.x = {1, 2, 3, 4, 5, 6};  // two samples of kNumFeatures = 3
  f.y = {0.5, -0.5};
  GYRO_ASSERT_OK_AND_ASSIGN(Dataset d, Dataset::FromFeatures(f));
  ASSERT_EQ(d.x.rows(), kNumFeatures);
  ASSERT_EQ(d.num_samples(), 2);
  EXPECT_EQ(d.x(0, 1), 4);
  EXPECT_EQ(d.x(2, 0), 3);
  EXPECT_EQ(d.y[1], -0.5);
}

TEST(DatasetTest, FromFeaturesRejectsWrongLength) {
  FeatureSet f;
  f.x = {1, 2, 3, 4};
  f.y = {0.5, -0.5};
  EXPECT_THAT(Dataset::FromFeatures(f), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(DatasetTest, ValidateShapeNamesRole) {
  Dataset d{Eigen::MatrixXd::Zero(2, 5), Eigen::VectorXd::Zero(5)};
  EXPECT_THAT(ValidateDatasetShape(d, 2, 1, "training set"), IsOk());
  EXPECT_THAT(ValidateDatasetShape(d, 3, 1, "training set"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("training set has 2")));
  EXPECT_THAT(ValidateDatasetShape(d, 2, 6, "validation set"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("validation set")));
  Dataset bad{Eigen::MatrixXd::Zero(2, 5), Eigen::VectorXd::Zero(4)};
  EXPECT_THAT(ValidateDatasetShape(bad, 2, 1, "training set"),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

}  // namespace
}  // namespace gyrocomp
