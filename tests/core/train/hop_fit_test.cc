#include "core/train/hop_fit.h"

#include <set>
#include <vector>

#include "core/data/preprocess.h"
#include "gtest/gtest.h"
#include "sim/simulator.h"

namespace gyrocomp {
namespace {

struct Bench {
  std::vector<sim::SimulatedRecord> sims;
  std::vector<Record> clean;  // preprocessed as Fit does
};

Bench Simulate(const std::string& serial, sim::Scenario scenario, int records) {
  Bench b;
  for (int k = 1; k <= records; ++k) {
    b.sims.push_back(*sim::Simulate(serial, scenario, static_cast<std::uint64_t>(k)));
    b.clean.push_back(*Preprocess(b.sims.back().record, PreprocessOptions{}));
  }
  return b;
}

// The hop state the rule reaches at every sample of `r`, decided samples
// only (-2 marks a sample not yet decided).
std::vector<int> TrackedModes(const HopModes& modes, const Normaliser& norm, const Record& r) {
  std::vector<int> out(r.size(), -2);
  HopFilter filter(modes.rule);
  HopSample s[2];
  for (std::size_t t = 0; t < r.size(); ++t) {
    const int n = filter.Push(norm.NormaliseIntensity(r.intensity_v[t]), s);
    for (int k = 0; k < n; ++k) out[static_cast<std::size_t>(s[k].index)] = modes.ModeOf(s[k].h);
  }
  return out;
}

TEST(HopFitTest, FindsEverySimulatedHopAndTheModesVisited) {
  for (const std::string serial : {"DILAG-1001", "DILAG-1002", "DILAG-1003"}) {
    const Bench hops = Simulate(serial, sim::Scenario::kModeHop, 3);
    const Bench steps = Simulate(serial, sim::Scenario::kCurrentStep, 2);
    std::vector<Record> all = hops.clean;
    all.insert(all.end(), steps.clean.begin(), steps.clean.end());
    const Normaliser norm = *Normaliser::Fit(all);
    int found = 0;
    const HopModes modes = FindHopModes(all, norm, {}, &found);

    std::size_t events = 0;
    std::set<int> visited;
    for (const auto& s : hops.sims) {
      events += s.truth.event_indices.size();
      for (int m : s.truth.mode)
        if (m != 0) visited.insert(m);
    }
    EXPECT_EQ(found, static_cast<int>(events)) << serial;
    ASSERT_TRUE(modes.enabled()) << serial;
    ASSERT_EQ(modes.levels.size(), visited.size()) << serial;
    // Mode 1 sits below the start mode in intensity, mode 2 above.
    if (visited.size() == 2) {
      EXPECT_LT(modes.levels[0], 0.0);
      EXPECT_GT(modes.levels[1], 0.0);
    }

    // Every decided sample is put in its true mode; none is left undecided
    // but a candidate at a record's end.
    for (std::size_t k = 0; k < hops.sims.size(); ++k) {
      const std::vector<int> tracked = TrackedModes(modes, norm, hops.clean[k]);
      const std::vector<int>& truth = hops.sims[k].truth.mode;
      for (std::size_t t = 2; t + 1 < tracked.size(); ++t) {
        ASSERT_NE(tracked[t], -2) << serial << " record " << k << " sample " << t;
        const int expected = truth[t] == 0 ? -1 : (visited.size() == 2 ? truth[t] - 1 : 0);
        ASSERT_EQ(tracked[t], expected) << serial << " record " << k << " sample " << t;
      }
    }
    // Current steps never count as hops.
    for (const Record& r : steps.clean) {
      HopFilter filter(modes.rule);
      HopSample s[2];
      for (double v : r.intensity_v) filter.Push(norm.NormaliseIntensity(v), s);
      EXPECT_EQ(filter.hop_state(), 0.0) << serial;
    }
  }
}

TEST(HopFitTest, RecordsWithoutHopsDisableTracking) {
  const Bench steps = Simulate("DILAG-1002", sim::Scenario::kCurrentStep, 2);
  const Bench startup = Simulate("DILAG-1002", sim::Scenario::kStartup, 2);
  std::vector<Record> all = steps.clean;
  all.insert(all.end(), startup.clean.begin(), startup.clean.end());
  int found = -1;
  const HopModes modes = FindHopModes(all, *Normaliser::Fit(all), {}, &found);
  EXPECT_EQ(found, 0);
  EXPECT_FALSE(modes.enabled());
  EXPECT_TRUE(modes.levels.empty());
}

TEST(HopFitTest, ModeOfMatchesWithinTolerance) {
  HopModes m;
  m.rule = {0.01, 0.3};
  m.tolerance = 0.002;
  m.levels = {-0.01, 0.012};
  EXPECT_EQ(m.ModeOf(0.0), -1);
  EXPECT_EQ(m.ModeOf(-0.0105), 0);
  EXPECT_EQ(m.ModeOf(0.0135), 1);
  EXPECT_EQ(m.ModeOf(0.02), -1);  // never seen: the start mode's behaviour
  EXPECT_TRUE(m.enabled());
}

}  // namespace
}  // namespace gyrocomp
