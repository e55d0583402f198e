#include "core/data/features.h"

#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

using ::testing::DoubleEq;
using ::testing::ElementsAre;
using ::testing::Pointwise;

Record MakeRecord(std::vector<double> bias_hz, std::vector<double> intensity_v) {
  Record r;
  for (std::size_t i = 0; i < bias_hz.size(); ++i) r.t_s.push_back(i);
  r.bias_hz = std::move(bias_hz);
  r.intensity_v = std::move(intensity_v);
  return r;
}

// Bias in [0, 8] Hz and intensity in [0, 4] V so normalised values are
// exact binary fractions and the features can be written down by hand.
Normaliser TestNormaliser() {
  Normaliser n;
  n.bias_min_hz = 0.0;
  n.bias_max_hz = 8.0;
  n.intensity_min_v = 0.0;
  n.intensity_max_v = 4.0;
  return n;
}

TEST(FeaturesTest, OneRecordByHand) {
  // Ī = 0, 0.25, 0.75, 0.5, 1;  b̄ = 0.125, 0.25, 0.5, 0.375, 1.
  const Record r = MakeRecord({1, 2, 4, 3, 8}, {0, 1, 3, 2, 4});
  const FeatureSet set = MakeFeatures({r}, TestNormaliser());
  ASSERT_EQ(set.num_samples(), 3);
  // t = 2: [0.75, 0.5, 0.5 - 0.25],  y = 0.5 - 0.25
  // t = 3: [0.5, -0.25, -0.25 - 0.5], y = 0.375 - 0.5
  // t = 4: [1, 0.5, 0.5 + 0.25],     y = 1 - 0.375
  EXPECT_THAT(set.x, ElementsAre(0.75, 0.5, 0.25,    //
                                 0.5, -0.25, -0.75,  //
                                 1.0, 0.5, 0.75));
  EXPECT_THAT(set.y, ElementsAre(0.25, -0.125, 0.625));
}

TEST(FeaturesTest, NeverCrossesRecords) {
  const Record a = MakeRecord({1, 2, 4}, {0, 1, 3});
  const Record b = MakeRecord({8, 0, 2, 6}, {4, 2, 2, 0});
  const FeatureSet set = MakeFeatures({a, b}, TestNormaliser());
  // a: t = 2 only.  b: t = 2, 3, each using only b's own samples:
  //   Ī_b = 1, 0.5, 0.5, 0;  b̄_b = 1, 0, 0.25, 0.75.
  ASSERT_EQ(set.num_samples(), 3);
  EXPECT_THAT(set.x, ElementsAre(0.75, 0.5, 0.25,    // a, t = 2
                                 0.5, 0.0, 0.5,      // b, t = 2
                                 0.0, -0.5, -0.5));  // b, t = 3
  EXPECT_THAT(set.y, ElementsAre(0.25, 0.25, 0.5));
  // Same as computing each record on its own and concatenating.
  const FeatureSet only_b = MakeFeatures({b}, TestNormaliser());
  EXPECT_THAT(std::vector<double>(set.x.begin() + 3, set.x.end()), Pointwise(DoubleEq(), only_b.x));
}

TEST(FeaturesTest, ShortRecordsContributeNothing) {
  const Record one = MakeRecord({1}, {1});
  const Record two = MakeRecord({1, 2}, {1, 2});
  const Record three = MakeRecord({1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(MakeFeatures({one, two}, TestNormaliser()).num_samples(), 0);
  const FeatureSet set = MakeFeatures({two, three, one}, TestNormaliser());
  ASSERT_EQ(set.num_samples(), 1);
  EXPECT_THAT(set.x, ElementsAre(0.75, 0.25, 0.0));
  EXPECT_THAT(set.y, ElementsAre(0.125));
  EXPECT_TRUE(MakeFeatures({}, TestNormaliser()).x.empty());
}

}  // namespace
}  // namespace gyrocomp
