#include "core/nn/gram.h"

#include "Eigen/Core"
#include "core/nn/uniform_random.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

Eigen::MatrixXd RandomMatrix(int rows, int cols, std::uint64_t seed) {
  SplitMix64 random(seed);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = random.NextSymmetricUnit();
  return m;
}

TEST(GramTest, LowerTriangleMatchesProductForManyShapes) {
  for (int p : {1, 2, 3, 4, 5, 7, 21, 26, 31}) {
    for (int rows : {2, 6, 64, 130}) {
      const Eigen::MatrixXd j = RandomMatrix(rows, p, 100 * p + rows);
      Eigen::MatrixXd a = RandomMatrix(p, p, 7);  // accumulates onto this
      const Eigen::MatrixXd start = a;
      AddLowerGram(j.data(), rows, p, a.data());
      const Eigen::MatrixXd expected = start + j.transpose() * j;
      for (int c = 0; c < p; ++c) {
        for (int r = 0; r < p; ++r) {
          if (r >= c) {
            EXPECT_NEAR(a(r, c), expected(r, c), 1e-13 * rows) << p << " " << rows;
          } else {
            EXPECT_EQ(a(r, c), start(r, c)) << "upper triangle must stay";
          }
        }
      }
    }
  }
}

TEST(GramTest, ZeroRowsAddNothing) {
  Eigen::MatrixXd j = RandomMatrix(8, 5, 3);
  Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(12, 5);
  padded.topRows(8) = j;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(5, 5);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(5, 5);
  AddLowerGram(j.data(), 8, 5, a.data());
  AddLowerGram(padded.data(), 12, 5, b.data());
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace gyrocomp
