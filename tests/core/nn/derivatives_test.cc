#include "core/nn/derivatives.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/nn/uniform_random.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

struct Problem {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
};

// Random inputs in (-1.5, 1.5) and targets from a smooth function, so the
// residuals are neither zero nor huge.
Problem MakeProblem(int num_inputs, Eigen::Index n, std::uint64_t seed) {
  SplitMix64 random(seed);
  Problem p{Eigen::MatrixXd(num_inputs, n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int k = 0; k < num_inputs; ++k) {
      p.x(k, i) = 1.5 * random.NextSymmetricUnit();
    }
    p.y[i] = 0.5 * std::sin(2.0 * p.x(0, i)) + 0.3 * p.x.col(i).prod();
  }
  return p;
}

double RelativeError(double a, double b) {
  return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-300});
}

// Central difference of f at p along coordinate j, step h.
template <typename F>
double CentralDifference(const F& f, Network* net, int j, double h) {
  const Eigen::VectorXd p = net->params();
  Eigen::VectorXd q = p;
  q[j] = p[j] + h;
  net->set_params(q);
  const double plus = f(*net);
  q[j] = p[j] - h;
  net->set_params(q);
  const double minus = f(*net);
  net->set_params(p);
  return (plus - minus) / (2.0 * h);
}

class DerivativesTest : public ::testing::TestWithParam<std::vector<int>> {};

TEST_P(DerivativesTest, MseGradientMatchesCentralDifferences) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom(GetParam(), 11));
  const Problem data = MakeProblem(GetParam()[0], 150, 12);
  Eigen::VectorXd gradient;
  const double mse = MeanSquaredErrorGradient(net, data.x, data.y, &gradient);
  EXPECT_EQ(mse, MeanSquaredError(net, data.x, data.y));
  ASSERT_EQ(gradient.size(), net.num_params());
  const auto f = [&](const Network& n) { return MeanSquaredError(n, data.x, data.y); };
  for (int j = 0; j < net.num_params(); ++j) {
    const double numeric = CentralDifference(f, &net, j, 1e-5);
    // Absolute floor for components that are ~0 by cancellation.
    EXPECT_TRUE(RelativeError(gradient[j], numeric) < 1e-6 ||
                std::fabs(gradient[j] - numeric) < 1e-10)
        << "param " << j << ": " << gradient[j] << " vs " << numeric;
  }
}

TEST_P(DerivativesTest, JacobianMatchesCentralDifferences) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom(GetParam(), 21));
  const Problem data = MakeProblem(GetParam()[0], 70, 22);
  const Eigen::MatrixXd jac = ResidualJacobian(net, data.x);
  ASSERT_EQ(jac.rows(), 70);
  ASSERT_EQ(jac.cols(), net.num_params());
  for (Eigen::Index i = 0; i < jac.rows(); i += 7) {
    const Eigen::VectorXd xi = data.x.col(i);
    const auto f = [&](const Network& n) {
      return n.Forward({xi.data(), static_cast<std::size_t>(xi.size())}) - data.y[i];
    };
    for (int j = 0; j < net.num_params(); ++j) {
      const double numeric = CentralDifference(f, &net, j, 1e-5);
      EXPECT_TRUE(RelativeError(jac(i, j), numeric) < 1e-6 ||
                  std::fabs(jac(i, j) - numeric) < 1e-10)
          << "sample " << i << " param " << j << ": " << jac(i, j) << " vs " << numeric;
    }
  }
}

TEST_P(DerivativesTest, NormalEquationsEqualExplicitJacobianProducts) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom(GetParam(), 31));
  // 300 samples: several full blocks and a partial one.
  const Problem data = MakeProblem(GetParam()[0], 300, 32);
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jte;
  const double sse = NormalEquations(net, data.x, data.y, &jtj, &jte);
  const Eigen::MatrixXd jac = ResidualJacobian(net, data.x);
  const Eigen::VectorXd e = net.ForwardBatch(data.x) - data.y;
  EXPECT_NEAR(sse, e.squaredNorm(), 1e-12 * e.squaredNorm());
  const Eigen::MatrixXd expected_jtj = jac.transpose() * jac;
  const Eigen::VectorXd expected_jte = jac.transpose() * e;
  EXPECT_LT((jtj - expected_jtj).norm(), 1e-12 * expected_jtj.norm());
  EXPECT_LT((jte - expected_jte).norm(), 1e-12 * expected_jte.norm());
  EXPECT_EQ(jtj, jtj.transpose());  // both triangles filled
  // The MSE gradient is (2/N) J'e.
  Eigen::VectorXd gradient;
  MeanSquaredErrorGradient(net, data.x, data.y, &gradient);
  EXPECT_LT((gradient - (2.0 / 300.0) * expected_jte).norm(), 1e-12 * gradient.norm());
}

INSTANTIATE_TEST_SUITE_P(Shapes, DerivativesTest,
                         ::testing::Values(std::vector<int>{3, 5, 1}, std::vector<int>{3, 2, 3, 1},
                                           std::vector<int>{3, 1}, std::vector<int>{3, 10, 1}));

TEST(DerivativesSingleTest, MseIsMeanOfSquaredForwardResiduals) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom({3, 5, 1}, 41));
  const Problem data = MakeProblem(3, 129, 42);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < 129; ++i) {
    const Eigen::VectorXd xi = data.x.col(i);
    const double e = net.Forward({xi.data(), 3}) - data.y[i];
    sum += e * e;
  }
  EXPECT_NEAR(MeanSquaredError(net, data.x, data.y), sum / 129.0, 1e-14 * sum / 129.0);
}

TEST(DerivativesSingleTest, BoundedMseIsExactBelowBoundAndALowerBoundAbove) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom({3, 5, 1}, 43));
  const Problem data = MakeProblem(3, 1000, 44);
  const double mse = MeanSquaredError(net, data.x, data.y);
  EXPECT_EQ(MeanSquaredError(net, data.x, data.y, mse), mse);
  EXPECT_EQ(MeanSquaredError(net, data.x, data.y, 2.0 * mse), mse);
  for (double fraction : {0.999, 0.5, 0.01}) {
    const double bound = fraction * mse;
    const double partial = MeanSquaredError(net, data.x, data.y, bound);
    EXPECT_GT(partial, bound);
    EXPECT_LE(partial, mse);
  }
  // A small bound is crossed after the first block or so.
  EXPECT_LT(MeanSquaredError(net, data.x, data.y, 0.01 * mse), 0.5 * mse);
}

TEST(DerivativesSingleTest, CachedPassesAreBitIdenticalToFreeFunctions) {
  GYRO_ASSERT_OK_AND_ASSIGN(Network a, Network::CreateRandom({3, 5, 1}, 45));
  GYRO_ASSERT_OK_AND_ASSIGN(Network b, Network::CreateRandom({3, 5, 1}, 46));
  GYRO_ASSERT_OK_AND_ASSIGN(Network deep, Network::CreateRandom({3, 2, 3, 1}, 47));
  const Problem data = MakeProblem(3, 333, 48);
  CachedPasses passes(data.x, data.y);
  Eigen::MatrixXd jtj_free;
  Eigen::VectorXd jte_free;
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jte;
  for (const Network* net : {&a, &b, &deep}) {
    const double sse_free = NormalEquations(*net, data.x, data.y, &jtj_free, &jte_free);
    // Miss (nothing cached for this network yet), then hit after an mse pass.
    EXPECT_EQ(passes.NormalEquations(*net, &jtj, &jte), sse_free);
    EXPECT_EQ(jtj, jtj_free);
    EXPECT_EQ(jte, jte_free);
    EXPECT_EQ(passes.MeanSquaredError(*net), MeanSquaredError(*net, data.x, data.y));
    EXPECT_EQ(passes.NormalEquations(*net, &jtj, &jte), sse_free);
    EXPECT_EQ(jtj, jtj_free);
    EXPECT_EQ(jte, jte_free);
  }
  // The cache belongs to the last complete pass: after an mse pass for `a`,
  // normal equations for `b` must not reuse it, nor after an early stop.
  passes.MeanSquaredError(a);
  const double sse_b = NormalEquations(b, data.x, data.y, &jtj_free, &jte_free);
  EXPECT_EQ(passes.NormalEquations(b, &jtj, &jte), sse_b);
  EXPECT_EQ(jtj, jtj_free);
  const double mse_b = MeanSquaredError(b, data.x, data.y);
  passes.MeanSquaredError(a);
  EXPECT_GT(passes.MeanSquaredError(b, 0.01 * mse_b), 0.01 * mse_b);
  EXPECT_EQ(passes.NormalEquations(b, &jtj, &jte), sse_b);
  EXPECT_EQ(jte, jte_free);
}

TEST(DerivativesSingleTest, JacobianOfSecondOutputsIgnored) {
  // Only the first output is modelled: its Jacobian has zeros for the
  // weights and bias feeding the second output.
  GYRO_ASSERT_OK_AND_ASSIGN(Network net, Network::CreateRandom({3, 4, 2}, 51));
  const Problem data = MakeProblem(3, 10, 52);
  const Eigen::MatrixXd jac = ResidualJacobian(net, data.x);
  // Output layer: W2 is 2 x 4 column-major from offset 16, b2 at 24.
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(jac.col(16 + 2 * k + 1).isZero());
  EXPECT_TRUE(jac.col(25).isZero());
  EXPECT_TRUE((jac.col(24).array() == 1.0).all());
}

}  // namespace
}  // namespace gyrocomp
