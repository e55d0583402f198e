#include "core/nn/compiled_ensemble.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/nn/network.h"
#include "core/nn/uniform_random.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

std::vector<Network> Members(int count, int hidden, std::uint64_t seed) {
  std::vector<Network> members;
  for (int k = 0; k < count; ++k) {
    members.push_back(*Network::CreateRandom({3, hidden, 1}, seed + static_cast<std::uint64_t>(k)));
  }
  return members;
}

// The anchored mean step as Model::PredictStep computes it.
double ExactStep(const std::vector<Network>& members, const double x[3], double* member_steps) {
  const double still[3] = {x[0], 0.0, 0.0};
  double sum = 0.0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const double y = members[k].Forward({x, 3}) - members[k].Forward({still, 3});
    member_steps[k] = y;
    sum += y;
  }
  return sum / static_cast<double>(members.size());
}

// Feature vectors over and past the table: u in [-1, 2], rates of every
// scale from read noise to current steps.
std::vector<double> Inputs(int n, std::uint64_t seed) {
  SplitMix64 random(seed);
  std::vector<double> x;
  for (int i = 0; i < n; ++i) {
    const double u = 0.5 + 1.5 * random.NextSymmetricUnit();
    const double scale = std::pow(10.0, -5.0 + 4.0 * (0.5 + 0.5 * random.NextSymmetricUnit()));
    x.push_back(u);
    x.push_back(scale * random.NextSymmetricUnit());
    x.push_back(0.1 * scale * random.NextSymmetricUnit());
  }
  return x;
}

bool SameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

TEST(CompiledEnsembleTest, AppliesToSingleHiddenLayerMembersOnly) {
  EXPECT_NE(CompiledEnsemble::Create(Members(3, 20, 1)), nullptr);
  EXPECT_EQ(CompiledEnsemble::Create({}), nullptr);
  EXPECT_EQ(CompiledEnsemble::Create({*Network::CreateRandom({3, 1}, 1)}), nullptr);
  EXPECT_EQ(CompiledEnsemble::Create({*Network::CreateRandom({3, 2, 3, 1}, 1)}), nullptr);
  std::vector<Network> mixed = Members(2, 5, 1);
  mixed.push_back(*Network::CreateRandom({3, 4, 4, 1}, 9));
  EXPECT_EQ(CompiledEnsemble::Create(mixed), nullptr);
}

// The stated bound holds against the exact anchored steps, member by member
// and for the mean, inside and outside the table.
TEST(CompiledEnsembleTest, StepsAreWithinTheStatedBoundOfTheExactSteps) {
  const std::vector<Network> members = Members(12, 20, 7);
  const auto compiled = CompiledEnsemble::Create(members);
  ASSERT_NE(compiled, nullptr);
  const double bound = compiled->step_error_bound();
  EXPECT_GT(bound, 0.0);
  EXPECT_LT(bound, 1e-13);  // U(-1, 1) weights: far below any bias resolution
  const std::vector<double> x = Inputs(20000, 3);
  std::vector<double> exact_members(12), compiled_members(12);
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); i += 3) {
    const double exact = ExactStep(members, &x[i], exact_members.data());
    const double step = compiled->Step(&x[i], compiled_members.data());
    ASSERT_LE(std::fabs(step - exact), bound) << "u " << x[i] << " du " << x[i + 1];
    for (int k = 0; k < 12; ++k) {
      ASSERT_LE(std::fabs(compiled_members[k] - exact_members[k]), bound) << "member " << k;
    }
    worst = std::max(worst, std::fabs(step - exact));
  }
  EXPECT_GT(worst, 0.0);  // the table is in use, not the exact pass everywhere
}

// Outside [kStillMinU, kStillMaxU) the still pass is the exact one, bit for
// bit; inside, at the nodes too.
TEST(CompiledEnsembleTest, StillPassIsExactOutsideTheTableAndAtItsNodes) {
  const std::vector<Network> members = Members(3, 20, 11);
  const auto compiled = CompiledEnsemble::Create(members);
  ASSERT_NE(compiled, nullptr);
  for (double u : {-3.0, -0.5000001, 1.5, 1.75, 40.0, -0.5, 0.0, 0.25, 1.0, 1.5 - 1.0 / 256}) {
    const double still[3] = {u, 0.0, 0.0};
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(SameBits(compiled->Still(k, u), members[k].Forward({still, 3})))
          << "u " << u << " member " << k;
    }
  }
}

// Steep first-layer weights make the interpolation error measurable: it
// stays under the bound, and the bound is not loose by more than 1000x (so a
// wrong error formula, or a coarser table, fails here).
TEST(CompiledEnsembleTest, BoundIsTightOnASteepMember) {
  Network net = *Network::CreateRandom({3, 8, 1}, 5);
  Eigen::VectorXd p = net.params();
  for (int j = 0; j < 8; ++j) p[j] *= 40.0;  // w0 in (-40, 40)
  net.set_params(p);
  const auto compiled = CompiledEnsemble::Create({net});
  ASSERT_NE(compiled, nullptr);
  const double bound = compiled->step_error_bound();
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double u = -0.5 + 2.0 * (i + 0.5) / 200000.0;
    const double still[3] = {u, 0.0, 0.0};
    worst = std::max(worst, std::fabs(compiled->Still(0, u) - net.Forward({still, 3})));
  }
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, bound / 1000.0) << "worst " << worst << " bound " << bound;
}

// StepBlock computes in every lane what Step computes for that column, bit
// for bit, for any count, with columns inside and outside the table.
TEST(CompiledEnsembleTest, BlockLanesAreBitIdenticalToStep) {
  constexpr int kB = CompiledEnsemble::kBlockSize;
  const std::vector<Network> members = Members(4, 20, 21);
  const auto compiled = CompiledEnsemble::Create(members);
  ASSERT_NE(compiled, nullptr);
  const std::vector<double> x = Inputs(kB, 5);
  for (int count : {1, 2, 31, 63, 64}) {
    std::vector<double> step(kB), member_steps(4 * kB), single(4);
    compiled->StepBlock(x.data(), count, step.data(), member_steps.data());
    for (int j = 0; j < count; ++j) {
      const double expected = compiled->Step(&x[3 * static_cast<std::size_t>(j)], single.data());
      ASSERT_TRUE(SameBits(step[j], expected)) << "count " << count << " column " << j;
      for (int k = 0; k < 4; ++k) {
        ASSERT_TRUE(SameBits(member_steps[k * kB + j], single[k])) << "member " << k;
      }
    }
  }
}

}  // namespace
}  // namespace gyrocomp
