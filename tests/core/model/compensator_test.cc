#include "core/model/compensator.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testutil/models.h"

namespace gyrocomp {
namespace {

using testing::RandomModel;
using testing::SmoothRecord;

bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(CompensatorTest, StreamingIsBitIdenticalToBatch) {
  for (auto hidden :
       {std::vector<int>{5}, std::vector<int>{2, 3}, std::vector<int>{}}) {
    auto model = std::make_shared<const Model>(RandomModel(hidden, 3, 7));
    const Record rec = SmoothRecord(5000);
    const Compensation batch = CompensateRecord(*model, rec);
    StreamingCompensator stream(model);
    for (std::size_t t = 0; t < rec.size(); ++t) {
      const auto out = stream.Step(rec.bias_hz[t], rec.intensity_v[t]);
      ASSERT_TRUE(
          BitEqual(out.compensated_bias_hz, batch.compensated_bias_hz[t]))
          << t;
      ASSERT_TRUE(BitEqual(out.predicted_drift_hz, batch.predicted_drift_hz[t]))
          << t;
    }
  }
}

// StepBatch in pieces of every awkward size (shorter than the scalar
// threshold, one short of / exactly / one past a block, across the record
// start) gives Step()'s numbers bit for bit, plain, anchored and ensembles.
TEST(CompensatorTest, StepBatchInAnyPiecesIsBitIdenticalToStep) {
  const Record rec = SmoothRecord(3000);
  const std::vector<std::size_t> pieces = {1,  2,  3,  15,  16,  17,
                                           63, 64, 65, 128, 200, 1000};
  for (bool anchored : {false, true}) {
    for (int members : {1, 3, -1}) {
      // -1: members of different shapes (3x5x1, 3x2x3x1, 3x5x1).
      Model m = RandomModel({5}, members < 0 ? 2 : members, 21);
      if (members < 0) {
        m.ensemble.insert(m.ensemble.begin() + 1,
                          *Network::CreateRandom({3, 2, 3, 1}, 5));
      }
      m.anchored = anchored;
      auto model = std::make_shared<const Model>(std::move(m));
      StreamingCompensator scalar(model);
      StreamingCompensator batched(model);
      std::vector<double> comp(rec.size()), drift(rec.size());
      std::size_t t = 0;
      for (std::size_t k = 0; t < rec.size(); ++k) {
        const std::size_t len =
            std::min(pieces[k % pieces.size()], rec.size() - t);
        batched.StepBatch(std::span(rec.bias_hz).subspan(t, len),
                          std::span(rec.intensity_v).subspan(t, len),
                          std::span(comp).subspan(t, len),
                          std::span(drift).subspan(t, len));
        t += len;
      }
      EXPECT_EQ(batched.samples_in_record(), static_cast<long>(rec.size()));
      for (std::size_t i = 0; i < rec.size(); ++i) {
        const auto out = scalar.Step(rec.bias_hz[i], rec.intensity_v[i]);
        ASSERT_TRUE(BitEqual(out.compensated_bias_hz, comp[i]))
            << "anchored " << anchored << " members " << members << " sample "
            << i;
        ASSERT_TRUE(BitEqual(out.predicted_drift_hz, drift[i])) << i;
      }
    }
  }
}

TEST(CompensatorTest, DriftIsZeroForTheFirstTwoSamplesAndAccumulatesAfter) {
  const Model model = RandomModel({5}, 1, 3);
  const Record rec = SmoothRecord(10);
  const Compensation c = CompensateRecord(model, rec);
  EXPECT_EQ(c.predicted_drift_hz[0], 0.0);
  EXPECT_EQ(c.predicted_drift_hz[1], 0.0);
  // D_2 = span * f(x_2) with x_2 computed by hand.
  const Normaliser& n = model.normaliser;
  const double i0 = n.NormaliseIntensity(rec.intensity_v[0]);
  const double i1 = n.NormaliseIntensity(rec.intensity_v[1]);
  const double i2 = n.NormaliseIntensity(rec.intensity_v[2]);
  const double x[3] = {i2, i2 - i1, (i2 - i1) - (i1 - i0)};
  EXPECT_DOUBLE_EQ(c.predicted_drift_hz[2],
                   n.bias_span_hz() * model.PredictStep(x));
  for (std::size_t t = 0; t < rec.size(); ++t) {
    EXPECT_DOUBLE_EQ(c.compensated_bias_hz[t],
                     rec.bias_hz[t] - c.predicted_drift_hz[t]);
  }
}

TEST(CompensatorTest, StartRecordResetsState) {
  auto model = std::make_shared<const Model>(RandomModel({5}, 2, 11));
  const Record a = SmoothRecord(300, 0.0);
  const Record b = SmoothRecord(200, 1.0);
  StreamingCompensator stream(model);
  for (std::size_t t = 0; t < a.size(); ++t)
    stream.Step(a.bias_hz[t], a.intensity_v[t]);
  stream.StartRecord();
  EXPECT_EQ(stream.samples_in_record(), 0);
  const Compensation expected = CompensateRecord(*model, b);
  for (std::size_t t = 0; t < b.size(); ++t) {
    const auto out = stream.Step(b.bias_hz[t], b.intensity_v[t]);
    ASSERT_TRUE(
        BitEqual(out.compensated_bias_hz, expected.compensated_bias_hz[t]))
        << t;
  }
}

TEST(CompensatorTest, HandlesTinyRecords) {
  const Model model = RandomModel({5}, 1, 3);
  for (int n : {0, 1, 2, 3}) {
    const Compensation c = CompensateRecord(model, SmoothRecord(n));
    EXPECT_EQ(c.compensated_bias_hz.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(c.predicted_drift_hz.size(), static_cast<std::size_t>(n));
  }
}

// Hop tracking decides some samples one sample late and runs sample by
// sample: every way of feeding a record gives the same bits.
TEST(CompensatorTest, HopTrackingStreamingIsBitIdenticalToBatch) {
  auto model = std::make_shared<const Model>(testing::HopModel({5}, 3, 11));
  const Record rec = testing::HoppingRecord(3000);
  const Compensation batch = CompensateRecord(*model, rec);
  StreamingCompensator stream(model);
  for (std::size_t t = 0; t < rec.size(); ++t) {
    const auto out = stream.Step(rec.bias_hz[t], rec.intensity_v[t]);
    ASSERT_TRUE(BitEqual(out.compensated_bias_hz, batch.compensated_bias_hz[t])) << t;
  }
  stream.StartRecord();
  std::vector<double> comp(rec.size()), drift(rec.size());
  std::size_t t = 0;
  for (std::size_t piece : {1, 7, 599, 600, 601, 2}) {
    piece = std::min(piece, rec.size() - t);
    stream.StepBatch(std::span(rec.bias_hz).subspan(t, piece),
                     std::span(rec.intensity_v).subspan(t, piece),
                     std::span(comp).subspan(t, piece), std::span(drift).subspan(t, piece));
    t += piece;
  }
  stream.StepBatch(std::span(rec.bias_hz).subspan(t), std::span(rec.intensity_v).subspan(t),
                   std::span(comp).subspan(t), std::span(drift).subspan(t));
  for (std::size_t k = 0; k < rec.size(); ++k) {
    ASSERT_TRUE(BitEqual(drift[k], batch.predicted_drift_hz[k])) << k;
  }
}

// With networks that predict nothing, the drift is the mode level alone:
// span * (offset + slope * u) while in a mode, back to 0 in the start mode,
// one sample late at each hop, and a glitch changes nothing.
TEST(CompensatorTest, ModeLevelFollowsTheHops) {
  Model m = testing::HopModel({5}, 1, 3);
  m.ensemble.front().set_params(Eigen::VectorXd::Zero(m.ensemble.front().num_params()));
  const Record rec = testing::HoppingRecord(1000);
  const Compensation c = CompensateRecord(m, rec);
  const double span = m.normaliser.bias_span_hz();
  const auto norm = [&](std::size_t t) { return m.normaliser.NormaliseIntensity(rec.intensity_v[t]); };
  double h = 0.0;  // the hop state by the rule: the sum of the hop samples' steps
  for (std::size_t t = 2; t < rec.size(); ++t) {
    const int phase = static_cast<int>(5 * t / rec.size());
    if (5 * (t - 1) / rec.size() != 5 * t / rec.size()) {
      h += norm(t) - norm(t - 1);
      continue;  // a hop sample: decided with the next sample
    }
    const double u = norm(t) - h;
    double expected = 0.0;
    if (phase == 1) expected = span * (0.05 - 0.4 * u);
    if (phase == 3) expected = span * (-0.03 + 0.7 * u);
    ASSERT_NEAR(c.predicted_drift_hz[t], expected, 1e-12) << t;
  }
}

}  // namespace
}  // namespace gyrocomp
