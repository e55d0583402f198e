#include "core/live/live_compensator.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "core/live/live_score.h"
#include "core/live/sample_flags.h"
#include "core/model/compensator.h"
#include "gtest/gtest.h"
#include "sim/fixtures/models.h"

namespace gyrocomp {
namespace {

using testing::HopModel;
using testing::HoppingRecord;
using testing::RandomModel;
using testing::SmoothRecord;

bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A record with every fault the live path handles: intensity glitches (one,
// a burst of 3), a stuck run, a long stuck run, bridged gaps and a gap over
// the limit.
Record FaultyRecord() {
  Record r = SmoothRecord(6000);
  r.intensity_v[500] += 0.02;
  for (int k = 0; k < 3; ++k) r.intensity_v[900 + k] -= 0.01;
  for (int k = 1; k < 20; ++k) r.intensity_v[1300 + k] = r.intensity_v[1300];
  for (int k = 1; k < 100; ++k) r.intensity_v[1700 + k] = r.intensity_v[1700];
  Record out;
  for (std::size_t t = 0; t < r.size(); ++t) {
    if ((t >= 2000 && t < 2010) || (t >= 3000 && t < 3600) || (t >= 4000 && t < 4040)) continue;
    // After sample 4500 the clock jumps by 2000 s: over the bridging limit.
    out.t_s.push_back(r.t_s[t] + (t >= 4500 ? 2000.0 : 0.0));
    out.bias_hz.push_back(r.bias_hz[t]);
    out.intensity_v.push_back(r.intensity_v[t]);
  }
  return out;
}

TEST(LiveCompensatorTest, AnyBatchSplitIsBitIdentical) {
  const Record rec = FaultyRecord();
  const std::vector<std::size_t> pieces = {1, 2, 3, 15, 16, 17, 63, 64, 65, 255, 256, 257, 1000};
  for (bool hops : {false, true}) {
    auto model =
        std::make_shared<const Model>(hops ? HopModel({5}, 3, 11) : RandomModel({5}, 3, 11));
    const LiveRun whole = RunLive(*model, rec);
    // 1 + 3 glitch samples; the end of the long stuck run may add some.
    EXPECT_GE(whole.counts.glitch_samples, 4);
    EXPECT_EQ(whole.counts.stuck_samples, 19);
    EXPECT_EQ(whole.counts.gaps, 3);
    EXPECT_EQ(whole.counts.missing_samples, 10 + 600 + 40);
    EXPECT_EQ(whole.counts.gap_resets, 1);
    LiveCompensator live(model);
    const std::size_t n = rec.size();
    std::vector<double> comp(n), drift(n);
    std::vector<std::uint32_t> flags(n);
    std::size_t t = 0;
    for (std::size_t k = 0; t < n; ++k) {
      const std::size_t len = std::min(pieces[k % pieces.size()], n - t);
      live.StepBatch(std::span(rec.t_s).subspan(t, len), std::span(rec.bias_hz).subspan(t, len),
                     std::span(rec.intensity_v).subspan(t, len), std::span(comp).subspan(t, len),
                     std::span(drift).subspan(t, len), std::span(flags).subspan(t, len));
      t += len;
    }
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_TRUE(BitEqual(comp[i], whole.compensation.compensated_bias_hz[i])) << hops << " " << i;
      ASSERT_TRUE(BitEqual(drift[i], whole.compensation.predicted_drift_hz[i])) << hops << " " << i;
      ASSERT_EQ(flags[i], whole.flags[i]) << hops << " " << i;
    }
  }
}

// Without faults the live path is the model's compensator: no sample held,
// the numbers bit for bit those of CompensateRecord.
TEST(LiveCompensatorTest, CleanRecordEqualsTheCompensator) {
  for (bool hops : {false, true}) {
    const Model model = hops ? HopModel({5}, 3, 11) : RandomModel({5}, 3, 11);
    const Record rec = SmoothRecord(3000);
    const LiveRun live = RunLive(model, rec);
    const Compensation plain = CompensateRecord(model, rec);
    for (std::size_t i = 0; i < rec.size(); ++i) {
      ASSERT_TRUE(BitEqual(live.compensation.compensated_bias_hz[i], plain.compensated_bias_hz[i]))
          << i;
      ASSERT_EQ(live.flags[i] & ~sample_flags::kWarmUp, 0u) << i;
    }
  }
}

TEST(LiveCompensatorTest, FlagsSayWhatHappened) {
  const Model model = RandomModel({5}, 1, 3);
  const Record rec = FaultyRecord();
  const LiveRun run = RunLive(model, rec);
  EXPECT_EQ(run.flags[0], sample_flags::kWarmUp);
  EXPECT_EQ(run.flags[500], sample_flags::kIntensityHeld);
  EXPECT_EQ(run.flags[501], sample_flags::kGlitchBridged);
  EXPECT_TRUE(run.flags[1301] & sample_flags::kStuck);
  EXPECT_EQ(run.flags[1320], sample_flags::kStuckBridged);
  EXPECT_EQ(run.flags[2000], sample_flags::kGapBridged);  // first sample after the gap
  std::size_t reset = 0;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    if (run.flags[i] & sample_flags::kGapReset) reset = i;
  }
  EXPECT_GT(reset, 0u);
  EXPECT_EQ(rec.t_s[reset] - rec.t_s[reset - 1], 2001.0);
}

// LiveDecisionLog: what the live path fed the model is enough to rebuild
// its answers (the contract matlab/gyrocomp_drift.m relies on).
TEST(LiveDecisionLogTest, ReplayingTheDecidedValuesGivesTheAnswers) {
  const Record rec = FaultyRecord();
  auto model = std::make_shared<const Model>(HopModel({5}, 3, 7));
  const LiveRun plain = RunLive(*model, rec);
  LiveDecisionLog log;
  const LiveRun logged = RunLive(*model, rec, {}, &log);
  ASSERT_GE(logged.counts.glitch_samples, 1);
  ASSERT_EQ(logged.counts.gaps, 3);
  ASSERT_EQ(logged.counts.gap_resets, 1);
  ASSERT_EQ(log.decided_through.size(), rec.size());
  ASSERT_EQ(log.feature_restarts.size(), 1u);
  // Every raw sample's intensity decided once (a glitch or stuck run is
  // replaced, not dropped), plus the missing samples of the bridged gaps.
  EXPECT_EQ(log.decided_intensity_v.size(),
            rec.size() + static_cast<std::size_t>(logged.counts.missing_samples));

  // The replay: the decided values through the model's compensator, the
  // features restarted where the log says.
  StreamingCompensator replay(model);
  std::vector<double> drift_after = {0.0};
  std::size_t restart = 0;
  for (std::size_t q = 0; q < log.decided_intensity_v.size(); ++q) {
    if (restart < log.feature_restarts.size() &&
        log.feature_restarts[restart] == static_cast<std::int64_t>(q)) {
      replay.RestartFeatures();
      ++restart;
    }
    drift_after.push_back(replay.Advance(log.decided_intensity_v[q]));
  }
  for (std::size_t j = 0; j < rec.size(); ++j) {
    const auto used = static_cast<std::size_t>(log.decided_through[j]);
    ASSERT_LE(used, log.decided_intensity_v.size());
    ASSERT_TRUE(BitEqual(drift_after[used], logged.compensation.predicted_drift_hz[j])) << j;
    // Keeping a log changes nothing.
    ASSERT_TRUE(BitEqual(plain.compensation.predicted_drift_hz[j],
                         logged.compensation.predicted_drift_hz[j]))
        << j;
    ASSERT_EQ(plain.flags[j], logged.flags[j]) << j;
  }
}

TEST(LiveDecisionLogTest, StartRecordClearsTheLog) {
  auto model = std::make_shared<const Model>(HopModel({5}, 3, 7));
  const Record rec = HoppingRecord(100);
  LiveCompensator live(model);
  LiveDecisionLog log;
  live.set_decision_log(&log);
  std::vector<double> comp(rec.size()), drift(rec.size());
  live.StepBatch(rec.t_s, rec.bias_hz, rec.intensity_v, comp, drift, {});
  EXPECT_EQ(log.decided_through.size(), rec.size());
  live.StartRecord();
  EXPECT_TRUE(log.decided_intensity_v.empty());
  EXPECT_TRUE(log.decided_through.empty());
}

}  // namespace
}  // namespace gyrocomp
