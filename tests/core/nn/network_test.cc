#include "core/nn/network.h"

#include <bit>
#include <cstdint>
#include <vector>

#include "core/nn/activation.h"
#include "core/nn/uniform_random.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

Eigen::MatrixXd RandomInputs(int rows, Eigen::Index cols, std::uint64_t seed, double scale) {
  SplitMix64 random(seed);
  Eigen::MatrixXd x(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) x(r, c) = scale * random.NextSymmetricUnit();
  }
  return x;
}

TEST(NetworkTest, CreateRejectsBadShapes) {
  EXPECT_THAT(Network::Create({}), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(Network::Create({3}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("2 layers")));
  EXPECT_THAT(Network::Create({3, 0, 1}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("layer 1")));
  EXPECT_THAT(Network::Create({3, -2, 1}), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(Network::Create({3, Network::kMaxWidth + 1, 1}),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(Network::CreateRandom({3, 5, 0}, 1), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(NetworkTest, ShapeAndZeroParameters) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::Create({3, 5, 1}));
  EXPECT_EQ(net.num_inputs(), 3);
  EXPECT_EQ(net.num_outputs(), 1);
  EXPECT_EQ(net.num_params(), 3 * 5 + 5 + 5 * 1 + 1);
  EXPECT_TRUE(net.params().isZero());
  GYRO_ASSERT_OK_AND_ASSIGN(Network deep, Network::Create({3, 2, 3, 1}));
  EXPECT_EQ(deep.num_params(), (6 + 2) + (6 + 3) + (3 + 1));
  GYRO_ASSERT_OK_AND_ASSIGN(Network wide, Network::Create({3, 64, 1}));
  EXPECT_EQ(wide.num_params(), 3 * 64 + 64 + 64 + 1);
}

TEST(NetworkTest, FlatLayoutIsColumnMajorWeightsThenBiasPerLayer) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::Create({2, 2, 1}));
  // W1 = [[0.1, 0.3], [0.2, 0.4]] (column-major: 0.1, 0.2, 0.3, 0.4),
  // b1 = [0.5, -0.6], W2 = [0.7, -0.8], b2 = 0.9.
  Eigen::VectorXd p(9);
  p << 0.1, 0.2, 0.3, 0.4, 0.5, -0.6, 0.7, -0.8, 0.9;
  net.set_params(p);
  const double x[2] = {1.5, -2.0};
  const double h0 = Tanh(0.5 + 0.1 * 1.5 + 0.3 * -2.0);
  const double h1 = Tanh(-0.6 + 0.2 * 1.5 + 0.4 * -2.0);
  EXPECT_DOUBLE_EQ(net.Forward(x), 0.9 + 0.7 * h0 - 0.8 * h1);
}

TEST(NetworkTest, LinearNetworkIsAffineMap) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::Create({3, 1}));
  Eigen::VectorXd p(4);
  p << 2.0, -1.0, 0.5, 0.25;
  net.set_params(p);
  const double x[3] = {1.0, 2.0, 4.0};
  EXPECT_EQ(net.Forward(x), 0.25 + 2.0 - 2.0 + 2.0);
}

TEST(NetworkTest, CreateRandomIsDeterministicAndUniformInOpenUnitInterval) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network a, Network::CreateRandom({3, 5, 1}, 17));
  GYRO_ASSERT_OK_AND_ASSIGN(Network b, Network::CreateRandom({3, 5, 1}, 17));
  GYRO_ASSERT_OK_AND_ASSIGN(Network c, Network::CreateRandom({3, 5, 1}, 18));
  EXPECT_EQ(a.params(), b.params());
  EXPECT_NE(a.params(), c.params());
  EXPECT_LT(a.params().cwiseAbs().maxCoeff(), 1.0);
  // Parameters are the generator's draws in flat-layout order.
  SplitMix64 random(17);
  for (int i = 0; i < a.num_params(); ++i) {
    EXPECT_EQ(a.params()[i], random.NextSymmetricUnit()) << i;
  }
}

TEST(NetworkTest, CreateRandomGoldenValuesArePlatformIndependent) {
  // Pinned bit patterns: any change to the generator or mapping breaks
  // reproducibility of stored seeds and must fail here.
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom({3, 5, 1}, 1));
  EXPECT_EQ(net.params()[0], 0x1.10a2dec890258p-3);
  EXPECT_EQ(net.params()[1], 0x1.f75c6d0b2c774p-2);
  EXPECT_EQ(net.params()[2], 0x1.e24e8bbbecc96p-1);
}

// ForwardBatch must equal Forward bit for bit, column by column, on random
// networks and inputs, for every code path: input widths with a fixed-width
// kernel (1..8), the any-width kernel (> 8), 1 and 2 hidden layers, batch
// sizes that are and are not multiples of the block size.
TEST(NetworkTest, ForwardBatchIsBitIdenticalToForward) {
  const std::vector<std::vector<int>> shapes = {
      {3, 5, 1},     {3, 2, 3, 1}, {3, 1},     {1, 4, 1},      {3, 8, 8, 1},
      {3, 12, 9, 1}, {10, 20, 1},  {3, 20, 1}, {3, 64, 64, 2}, {2, 7, 3, 5, 1}};
  const std::vector<Eigen::Index> counts = {1, 63, 64, 65, 200, 1000};
  std::uint64_t seed = 100;
  for (const std::vector<int>& shape : shapes) {
    for (Eigen::Index n : counts) {
      GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom(shape, ++seed));
      // Wide inputs so the hidden units saturate, too.
      const Eigen::MatrixXd x = RandomInputs(shape[0], n, ++seed, 4.0);
      const Eigen::VectorXd batch = net.ForwardBatch(x);
      ASSERT_EQ(batch.size(), n);
      for (Eigen::Index i = 0; i < n; ++i) {
        const double single = net.Forward({x.col(i).data(), static_cast<std::size_t>(x.rows())});
        ASSERT_EQ(std::bit_cast<std::uint64_t>(batch[i]), std::bit_cast<std::uint64_t>(single))
            << "shape size " << shape.size() << " n " << n << " column " << i;
      }
    }
  }
}

TEST(NetworkTest, ForwardBatchOfNoSamplesIsEmpty) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom({3, 5, 1}, 3));
  EXPECT_EQ(net.ForwardBatch(Eigen::MatrixXd(3, 0)).size(), 0);
}

TEST(NetworkTest, SetParamsChangesOutput) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom({3, 5, 1}, 5));
  const double x[3] = {0.1, 0.2, 0.3};
  const double before = net.Forward(x);
  Eigen::VectorXd p = net.params();
  p[net.num_params() - 1] += 1.0;  // output bias
  net.set_params(p);
  EXPECT_DOUBLE_EQ(net.Forward(x), before + 1.0);
}

}  // namespace
}  // namespace gyrocomp
