#include "matlab/model_mat.h"

#include <cmath>

#include "gtest/gtest.h"
#include "sim/fixtures/models.h"

namespace gyrocomp::matlab {
namespace {

TEST(ModelMatTest, MembersWeightsAsTheNetworkUsesThem) {
  const Model model = gyrocomp::testing::HopModel({4}, 2, 5);
  const MatValue v = ModelToMat(model);
  const MatValue* members = v.Find("members");
  ASSERT_NE(members, nullptr);
  ASSERT_EQ(members->elements.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const MatValue& m = members->elements[k];
    const MatValue& W = *m.Find("W");
    const MatValue& b = *m.Find("b");
    ASSERT_EQ(W.elements.size(), 2u);
    EXPECT_EQ(W.elements[0].rows, 4u);
    EXPECT_EQ(W.elements[0].cols, 3u);
    EXPECT_EQ(W.elements[1].rows, 1u);
    // The forward pass from W and b equals Network::Forward.
    const double x[3] = {0.3, -0.01, 0.002};
    double y = b.elements[1].numbers[0];
    for (std::size_t j = 0; j < 4; ++j) {
      double z = b.elements[0].numbers[j];
      for (std::size_t i = 0; i < 3; ++i) z += W.elements[0].numbers[i * 4 + j] * x[i];
      y += W.elements[1].numbers[j] * std::tanh(z);
    }
    EXPECT_NEAR(y, model.ensemble[k].Forward({x, 3}), 1e-14);
  }
  EXPECT_EQ(v.Find("anchored")->kind, MatValue::Kind::kLogical);
  EXPECT_EQ(v.Find("hops")->Find("levels")->numbers, model.hops.levels);
  EXPECT_EQ(v.Find("mode_offset")->numbers, model.mode_offset);
  EXPECT_EQ(v.Find("normaliser")->Find("bias_max_hz")->numbers[0], model.normaliser.bias_max_hz);
}

TEST(ModelMatTest, NoHopTrackingHasAnInfiniteThreshold) {
  const MatValue v = ModelToMat(gyrocomp::testing::RandomModel({4}, 1, 5));
  EXPECT_EQ(v.Find("hops")->Find("enabled")->numbers[0], 0.0);
  EXPECT_TRUE(std::isinf(v.Find("hops")->Find("jump_threshold")->numbers[0]));
  EXPECT_EQ(v.Find("mode_offset")->rows, 0u);
}

}  // namespace
}  // namespace gyrocomp::matlab
