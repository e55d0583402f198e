// The open-streams list and its decimated tap.

#include "server/engine/open_streams.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

TEST(OpenStreamsTest, ListedWhileTheHandleLives) {
  OpenStreams streams;
  {
    OpenStreams::Handle a = streams.Open("SN-1", 3, "token \"bench\"");
    OpenStreams::Handle b = streams.Open("SN-2", 1, "peer ipv4:127.0.0.1");
    std::vector<OpenStreams::Info> list = streams.List();
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[0].serial, "SN-1");
    EXPECT_EQ(list[0].version, 3);
    EXPECT_EQ(list[0].client, "token \"bench\"");
    EXPECT_NE(list[0].id, list[1].id);
    EXPECT_NE(streams.Find(list[1].id), nullptr);
    OpenStreams::Handle moved = std::move(a);
    EXPECT_EQ(streams.List().size(), 2u);
  }
  EXPECT_TRUE(streams.List().empty());
}

TEST(OpenStreamsTest, BinsKeepMeansAndRollingStdMatchesDirect) {
  OpenStreams streams;
  OpenStreams::Handle h = streams.Open("SN", 1, "c");
  std::vector<double> t, raw, comp;
  const std::vector<std::uint32_t> flags(1000, 0);
  for (int i = 0; i < 1000; ++i) {  // 1 kHz for 1 s: 20 bins of 50 samples
    t.push_back(i * 0.001);
    raw.push_back(100.0 + std::sin(i * 0.01));
    comp.push_back(100.0 + 0.1 * std::cos(i * 0.3));
  }
  // In batches of 37 samples, as a stream would send them.
  for (std::size_t i = 0; i < t.size(); i += 37) {
    const std::size_t n = std::min<std::size_t>(37, t.size() - i);
    h.get()->Publish({t.data() + i, n}, {raw.data() + i, n}, {comp.data() + i, n},
                     {flags.data() + i, n}, {});
  }
  const std::vector<OpenStreams::Bin> bins = h.get()->Bins();
  // 0.05 s bins; a sample on a boundary may fall either side in floating
  // point.
  ASSERT_GE(bins.size(), 20u);
  ASSERT_LE(bins.size(), 21u);
  EXPECT_NEAR(static_cast<double>(bins[1].count), 50.0, 1.0);
  EXPECT_NEAR(bins[1].t_s, 0.05, 1e-12);
  std::int64_t total = 0;
  for (const OpenStreams::Bin& b : bins) total += b.count;
  EXPECT_EQ(total, 1000);
  EXPECT_EQ(h.get()->info().samples, 1000);

  auto std_of = [](const std::vector<double>& v) {
    double mean = 0;
    for (double x : v) mean += x;
    mean /= v.size();
    double ss = 0;
    for (double x : v) ss += (x - mean) * (x - mean);
    return std::sqrt(ss / (v.size() - 1));
  };
  const RollingStd rolling = CombineBins(bins);
  EXPECT_EQ(rolling.samples, 1000);
  EXPECT_NEAR(rolling.raw_hz, std_of(raw), 1e-9);
  EXPECT_NEAR(rolling.compensated_hz, std_of(comp), 1e-9);
  EXPECT_EQ(rolling.flagged, 0);
  EXPECT_EQ(rolling.sigma_count, 0);  // no confidence
}

// Flagged samples are counted and the confidence summed per bin, so the
// Live page's window figures equal a direct count over the same samples.
TEST(OpenStreamsTest, CountsFlaggedSamplesAndSumsTheConfidence) {
  OpenStreams streams;
  OpenStreams::Handle h = streams.Open("SN", 1, "c");
  std::vector<double> t, v, sigma;
  std::vector<std::uint32_t> flags;
  for (int i = 0; i < 400; ++i) {  // 20 s at 20 Hz
    t.push_back(i * 0.05);
    v.push_back(0.5);
    flags.push_back(i % 7 == 0 ? 2u : 0u);
    sigma.push_back(0.001 * (1 + i % 3));
  }
  for (std::size_t i = 0; i < t.size(); i += 64) {
    const std::size_t n = std::min<std::size_t>(64, t.size() - i);
    h.get()->Publish({t.data() + i, n}, {v.data() + i, n}, {v.data() + i, n}, {flags.data() + i, n},
                     {sigma.data() + i, n});
  }
  const RollingStd all = CombineBins(h.get()->Bins());
  EXPECT_EQ(all.samples, 400);
  EXPECT_EQ(all.flagged, 58);  // i = 0, 7, ..., 399
  EXPECT_EQ(all.sigma_count, 400);
  double want = 0.0;
  for (double s : sigma) want += s;
  EXPECT_NEAR(all.sigma_sum_hz, want, 1e-12);
  EXPECT_FALSE(h.get()->info().alarmed);
  h.get()->SetAlarmed(true);
  EXPECT_TRUE(h.get()->info().alarmed);
  EXPECT_TRUE(streams.List()[0].alarmed);
}

TEST(OpenStreamsTest, KeepsTheLastBinsAndTimeNeverGoesBack) {
  OpenStreams streams;
  OpenStreams::Handle h = streams.Open("SN", 1, "c");
  std::vector<double> t, v;
  for (int i = 0; i < 2000; ++i) {  // 100 s at 20 Hz: more bins than kept
    t.push_back(i * 0.05);
    v.push_back(1.0);
  }
  const std::vector<std::uint32_t> flags(t.size(), 0);
  h.get()->Publish(t, v, v, flags, {});
  h.get()->Publish(t, v, v, flags, {});  // a second record starting again at t = 0
  const std::vector<OpenStreams::Bin> bins = h.get()->Bins();
  ASSERT_EQ(bins.size(), OpenStreams::kBins);
  for (std::size_t i = 1; i < bins.size(); ++i) EXPECT_GT(bins[i].t_s, bins[i - 1].t_s) << i;
}

}  // namespace
}  // namespace gyrocomp
