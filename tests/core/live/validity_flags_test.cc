// The validity flags of the live path: an intensity outside the model's
// training range and a laser mode the model does not know are flagged on
// exactly the samples they concern, and on no other.

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

#include "core/live/live_compensator.h"
#include "core/live/live_score.h"
#include "core/live/sample_flags.h"
#include "gtest/gtest.h"
#include "sim/fixtures/models.h"

namespace gyrocomp {
namespace {

using testing::HopModel;
using testing::HoppingRecord;
using testing::RandomModel;
using testing::SmoothRecord;

// The samples whose word has `bit`.
std::vector<std::size_t> Flagged(const std::vector<std::uint32_t>& flags, std::uint32_t bit) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i] & bit) out.push_back(i);
  }
  return out;
}

// The flags of `record` fed in pieces of `piece` samples.
std::vector<std::uint32_t> FlagsInPieces(const Model& model, const Record& rec, std::size_t piece) {
  LiveCompensator live(std::make_shared<const Model>(model));
  const std::size_t n = rec.size();
  std::vector<double> comp(n), drift(n);
  std::vector<std::uint32_t> flags(n);
  for (std::size_t t = 0; t < n; t += piece) {
    const std::size_t len = std::min(piece, n - t);
    live.StepBatch(std::span(rec.t_s).subspan(t, len), std::span(rec.bias_hz).subspan(t, len),
                   std::span(rec.intensity_v).subspan(t, len), std::span(comp).subspan(t, len),
                   std::span(drift).subspan(t, len), std::span(flags).subspan(t, len));
  }
  return flags;
}

// RandomModel's normaliser spans 1.9-2.1 V, so with the default 10 % margin
// the accepted range is 1.88-2.12 V. A smooth bump of 0.2 V over samples
// 1000-1499 takes SmoothRecord (2 +- 0.06 V) above it for a while, slowly
// enough that the intensity guard holds nothing.
Record BumpedRecord() {
  Record r = SmoothRecord(3000);
  for (int t = 1000; t < 1500; ++t) {
    const double s = std::sin(std::numbers::pi * (t - 1000) / 500.0);
    r.intensity_v[static_cast<std::size_t>(t)] += 0.2 * s * s;
  }
  return r;
}

TEST(ValidityFlagsTest, IntensityOutsideTheTrainingRangeIsFlaggedOnExactlyThoseSamples) {
  const Model model = RandomModel({5}, 3, 11);
  const Record rec = BumpedRecord();
  const LiveRun run = RunLive(model, rec);
  std::vector<std::size_t> expected;
  for (std::size_t t = 0; t < rec.size(); ++t) {
    if (rec.intensity_v[t] > 2.12 || rec.intensity_v[t] < 1.88) expected.push_back(t);
  }
  ASSERT_GT(expected.size(), 50u);
  EXPECT_GE(expected.front(), 1000u);
  EXPECT_LT(expected.back(), 1500u);
  EXPECT_EQ(Flagged(run.flags, sample_flags::kIntensityOutOfRange), expected);
  // The bump is smooth: no guard decision, no other flag past the warm-up.
  for (std::size_t t = 8; t < rec.size(); ++t) {
    ASSERT_EQ(run.flags[t] & ~sample_flags::kIntensityOutOfRange, 0u) << t;
  }
}

TEST(ValidityFlagsTest, TheMarginIsAnOption) {
  const Model model = RandomModel({5}, 3, 11);
  const Record rec = BumpedRecord();
  LiveOptions wide;
  wide.intensity_range_margin = 1.0;  // 1.7-2.3 V: the bump stays inside
  EXPECT_TRUE(Flagged(RunLive(model, rec, wide).flags, sample_flags::kIntensityOutOfRange).empty());
  LiveOptions none;
  none.intensity_range_margin = 0.0;  // 1.9-2.1 V: more samples outside
  EXPECT_GT(Flagged(RunLive(model, rec, none).flags, sample_flags::kIntensityOutOfRange).size(),
            Flagged(RunLive(model, rec).flags, sample_flags::kIntensityOutOfRange).size());
  // A record inside the range has no such flag (nor does a low dip inside).
  EXPECT_TRUE(Flagged(RunLive(model, SmoothRecord(3000)).flags, sample_flags::kIntensityOutOfRange)
                  .empty());
}

// HoppingRecord visits the start mode, the mode below (hop state -0.05) and
// the mode above (+0.05). A model that knows both flags nothing; one that
// knows only the mode below flags the stay in the mode above, from the
// hop's decision (the guard holds a hop for up to 3 samples, the hop filter
// decides it one sample late) to the hop back's.
TEST(ValidityFlagsTest, AModeNoTrainingRecordReachedIsFlaggedWhileTheGyroIsInIt) {
  constexpr int kN = 5000;
  const Record rec = HoppingRecord(kN);
  const Model known = HopModel({5}, 3, 11);
  EXPECT_TRUE(Flagged(RunLive(known, rec).flags, sample_flags::kModeUntracked).empty());

  Model partial = known;
  partial.hops.levels = {-0.05};
  partial.mode_offset = {0.05};
  partial.mode_slope = {-0.4};
  const LiveRun run = RunLive(partial, rec);
  const std::vector<std::size_t> flagged = Flagged(run.flags, sample_flags::kModeUntracked);
  ASSERT_FALSE(flagged.empty());
  const std::size_t up = 3 * kN / 5, back = 4 * kN / 5;
  EXPECT_GE(flagged.front(), up);
  EXPECT_LE(flagged.front(), up + 4);
  EXPECT_GE(flagged.back(), back - 1);
  EXPECT_LE(flagged.back(), back + 4);
  EXPECT_EQ(flagged.size(), flagged.back() - flagged.front() + 1);  // one run, no holes

  // A model without hop tracking has one mode and never flags one.
  EXPECT_TRUE(
      Flagged(RunLive(RandomModel({5}, 3, 11), rec).flags, sample_flags::kModeUntracked).empty());
}

TEST(ValidityFlagsTest, FlagsDoNotDependOnTheBatchSplit) {
  Model partial = HopModel({5}, 3, 11);
  partial.hops.levels = {-0.05};
  partial.mode_offset = {0.05};
  partial.mode_slope = {-0.4};
  Record rec = HoppingRecord(5000);
  for (int t = 2000; t < 2100; ++t) rec.intensity_v[static_cast<std::size_t>(t)] += 0.2;
  const std::vector<std::uint32_t> whole = RunLive(partial, rec).flags;
  ASSERT_FALSE(Flagged(whole, sample_flags::kIntensityOutOfRange).empty());
  ASSERT_FALSE(Flagged(whole, sample_flags::kModeUntracked).empty());
  for (std::size_t piece : {1u, 7u, 64u, 257u}) {
    EXPECT_EQ(FlagsInPieces(partial, rec, piece), whole) << piece;
  }
}

// The confidence is the model's scale times the members' spread after the
// values each answer used, and does not depend on the batch split either.
TEST(ValidityFlagsTest, ConfidenceIsScaledSpreadForAnySplit) {
  Model model = HopModel({5}, 3, 11);
  const Record rec = HoppingRecord(3000);
  EXPECT_TRUE(RunLive(model, rec).drift_sigma_hz.empty());  // no confidence
  model.confidence_scale = 2.0;
  const LiveRun run = RunLive(model, rec);
  ASSERT_EQ(run.drift_sigma_hz.size(), rec.size());
  Model unit = model;
  unit.confidence_scale = 1.0;
  const LiveRun unit_run = RunLive(unit, rec);
  for (std::size_t t = 0; t < rec.size(); ++t) {
    ASSERT_EQ(run.drift_sigma_hz[t], 2.0 * unit_run.drift_sigma_hz[t]) << t;
  }
  EXPECT_EQ(run.drift_sigma_hz[0], 0.0);
  EXPECT_GT(run.drift_sigma_hz.back(), 0.0);
  for (std::size_t piece : {1u, 7u, 300u}) {
    LiveCompensator live(std::make_shared<const Model>(model));
    const std::size_t n = rec.size();
    std::vector<double> comp(n), drift(n), sigma(n);
    std::vector<std::uint32_t> flags(n);
    for (std::size_t t = 0; t < n; t += piece) {
      const std::size_t len = std::min(piece, n - t);
      live.StepBatch(std::span(rec.t_s).subspan(t, len), std::span(rec.bias_hz).subspan(t, len),
                     std::span(rec.intensity_v).subspan(t, len), std::span(comp).subspan(t, len),
                     std::span(drift).subspan(t, len), std::span(flags).subspan(t, len),
                     std::span(sigma).subspan(t, len));
    }
    EXPECT_EQ(sigma, run.drift_sigma_hz) << piece;
  }
}

}  // namespace
}  // namespace gyrocomp
