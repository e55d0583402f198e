// The members' drift spread (StreamingCompensator::drift_spread_hz): each
// member's own drift sum is exactly what that member alone would predict,
// the spread is their sample std, and tracking it changes no output.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "core/model/compensator.h"
#include "gtest/gtest.h"
#include "sim/fixtures/models.h"

namespace gyrocomp {
namespace {

using testing::HopModel;
using testing::HoppingRecord;
using testing::RandomModel;

bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The spread after each sample, fed in pieces of `piece` samples.
std::vector<double> Spread(const Model& model, const Record& rec, std::size_t piece,
                           std::vector<double>* drift) {
  StreamingCompensator c(std::make_shared<const Model>(model));
  const std::size_t n = rec.size();
  std::vector<double> spread(n);
  drift->assign(n, 0.0);
  for (std::size_t t = 0; t < n; t += piece) {
    const std::size_t len = std::min(piece, n - t);
    StreamingCompensator::Trace trace;
    trace.spread_hz = std::span(spread).subspan(t, len);
    c.AdvanceBatch(std::span(rec.intensity_v).subspan(t, len), std::span(*drift).subspan(t, len),
                   trace);
  }
  return spread;
}

TEST(MemberSpreadTest, SpreadIsTheSampleStdOfTheMembersOwnDrifts) {
  for (bool hops : {false, true}) {
    Model model = hops ? HopModel({5}, 4, 21) : RandomModel({5}, 4, 21);
    model.anchored = true;
    model.confidence_scale = 1.0;
    const Record rec = HoppingRecord(3000);
    // Member k alone: a one-member model (its mean step is its own step).
    std::vector<Compensation> alone;
    for (const Network& net : model.ensemble) {
      Model one = model;
      one.ensemble = {net};
      one.confidence_scale = 0.0;
      alone.push_back(CompensateRecord(one, rec));
    }
    std::vector<double> drift;
    for (std::size_t piece : {1u, 5u, 64u, 3000u}) {
      const std::vector<double> spread = Spread(model, rec, piece, &drift);
      for (std::size_t t = 0; t < rec.size(); ++t) {
        double mean = 0.0;
        for (const Compensation& a : alone) mean += a.predicted_drift_hz[t];
        mean /= 4.0;
        double sq = 0.0;
        for (const Compensation& a : alone) {
          sq += (a.predicted_drift_hz[t] - mean) * (a.predicted_drift_hz[t] - mean);
        }
        // With hop tracking each one-member drift also carries the (shared)
        // mode level, which the spread subtracts out: equal to rounding.
        ASSERT_NEAR(spread[t], std::sqrt(sq / 3.0), 1e-12 + 1e-9 * std::sqrt(sq / 3.0))
            << hops << " " << piece << " " << t;
      }
    }
    EXPECT_GT(Spread(model, rec, 64, &drift).back(), 0.0);
  }
}

TEST(MemberSpreadTest, TrackingTheSpreadChangesNoOutput) {
  for (bool hops : {false, true}) {
    Model plain = hops ? HopModel({5}, 3, 5) : RandomModel({5}, 3, 5);
    Model tracked = plain;
    tracked.confidence_scale = 2.5;
    const Record rec = HoppingRecord(2000);
    const Compensation a = CompensateRecord(plain, rec);
    const Compensation b = CompensateRecord(tracked, rec);
    for (std::size_t t = 0; t < rec.size(); ++t) {
      ASSERT_TRUE(BitEqual(a.predicted_drift_hz[t], b.predicted_drift_hz[t])) << hops << " " << t;
    }
  }
}

TEST(MemberSpreadTest, NoSpreadWithoutConfidenceOrWithOneMember) {
  const Record rec = HoppingRecord(500);
  std::vector<double> drift;
  Model one = RandomModel({5}, 1, 5);
  one.confidence_scale = 1.0;  // one member: has_confidence() is false
  EXPECT_FALSE(one.has_confidence());
  for (double s : Spread(one, rec, 64, &drift)) ASSERT_EQ(s, 0.0);
  for (double s : Spread(RandomModel({5}, 3, 5), rec, 64, &drift)) ASSERT_EQ(s, 0.0);
}

}  // namespace
}  // namespace gyrocomp
