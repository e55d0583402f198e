#include "core/model/compensator.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "sim/fixtures/models.h"

namespace gyrocomp {
namespace {

using testing::RandomModel;
using testing::SmoothRecord;

bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(CompensatorTest, StreamingIsBitIdenticalToBatch) {
  for (auto hidden : {std::vector<int>{5}, std::vector<int>{2, 3}, std::vector<int>{}}) {
    auto model = std::make_shared<const Model>(RandomModel(hidden, 3, 7));
    const Record rec = SmoothRecord(5000);
    const Compensation batch = CompensateRecord(*model, rec);
    StreamingCompensator stream(model);
    for (std::size_t t = 0; t < rec.size(); ++t) {
      const auto out = stream.Step(rec.bias_hz[t], rec.intensity_v[t]);
      ASSERT_TRUE(BitEqual(out.compensated_bias_hz, batch.compensated_bias_hz[t])) << t;
      ASSERT_TRUE(BitEqual(out.predicted_drift_hz, batch.predicted_drift_hz[t])) << t;
    }
  }
}

// StepBatch in pieces of every awkward size (shorter than the scalar
// threshold, one short of / exactly / one past a block, across the record
// start) gives Step()'s numbers bit for bit, plain, anchored and ensembles.
TEST(CompensatorTest, StepBatchInAnyPiecesIsBitIdenticalToStep) {
  const Record rec = SmoothRecord(3000);
  const std::vector<std::size_t> pieces = {1, 2, 3, 15, 16, 17, 63, 64, 65, 128, 200, 1000};
  for (bool anchored : {false, true}) {
    for (int members : {1, 3, -1}) {
      // -1: members of different shapes (3x5x1, 3x2x3x1, 3x5x1).
      Model m = RandomModel({5}, members < 0 ? 2 : members, 21);
      if (members < 0) {
        m.ensemble.insert(m.ensemble.begin() + 1, *Network::CreateRandom({3, 2, 3, 1}, 5));
      }
      m.anchored = anchored;
      auto model = std::make_shared<const Model>(std::move(m));
      StreamingCompensator scalar(model);
      StreamingCompensator batched(model);
      std::vector<double> comp(rec.size()), drift(rec.size());
      std::size_t t = 0;
      for (std::size_t k = 0; t < rec.size(); ++k) {
        const std::size_t len = std::min(pieces[k % pieces.size()], rec.size() - t);
        batched.StepBatch(std::span(rec.bias_hz).subspan(t, len),
                          std::span(rec.intensity_v).subspan(t, len),
                          std::span(comp).subspan(t, len), std::span(drift).subspan(t, len));
        t += len;
      }
      EXPECT_EQ(batched.samples_in_record(), static_cast<long>(rec.size()));
      for (std::size_t i = 0; i < rec.size(); ++i) {
        const auto out = scalar.Step(rec.bias_hz[i], rec.intensity_v[i]);
        ASSERT_TRUE(BitEqual(out.compensated_bias_hz, comp[i]))
            << "anchored " << anchored << " members " << members << " sample " << i;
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
  EXPECT_DOUBLE_EQ(c.predicted_drift_hz[2], n.bias_span_hz() * model.PredictStep(x));
  for (std::size_t t = 0; t < rec.size(); ++t) {
    EXPECT_DOUBLE_EQ(c.compensated_bias_hz[t], rec.bias_hz[t] - c.predicted_drift_hz[t]);
  }
}

TEST(CompensatorTest, StartRecordResetsState) {
  auto model = std::make_shared<const Model>(RandomModel({5}, 2, 11));
  const Record a = SmoothRecord(300, 0.0);
  const Record b = SmoothRecord(200, 1.0);
  StreamingCompensator stream(model);
  for (std::size_t t = 0; t < a.size(); ++t) stream.Step(a.bias_hz[t], a.intensity_v[t]);
  stream.StartRecord();
  EXPECT_EQ(stream.samples_in_record(), 0);
  const Compensation expected = CompensateRecord(*model, b);
  for (std::size_t t = 0; t < b.size(); ++t) {
    const auto out = stream.Step(b.bias_hz[t], b.intensity_v[t]);
    ASSERT_TRUE(BitEqual(out.compensated_bias_hz, expected.compensated_bias_hz[t])) << t;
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

// Hop candidates every few samples (2 to 13 apart, so they fall on every
// position of a block): hops up and down, one-sample glitches, and two
// growing steps in a row (both candidates, the first one not a hop).
Record DenselyHoppingRecord(int n) {
  Record r = testing::HoppingRecord(n);
  const int gaps[] = {2, 3, 5, 7, 11, 13, 4, 6};
  double level = 0.0;
  int event = 0;
  int next = 5;
  for (int t = 0; t < n; ++t) {
    double extra = 0.0;
    if (t == next) {
      switch (event++ % 5) {
        case 0:
          level += 0.01;
          break;  // hop up
        case 1:
          level -= 0.01;
          break;  // hop down
        case 2:
          extra = 0.01;
          break;  // glitch
        case 3:
          level += 0.005;
          break;  // growing pair...
        case 4:
          level -= 0.005;
          break;  // back down
      }
      if (event % 5 == 4) {  // ...whose second step follows at once
        r.intensity_v[static_cast<std::size_t>(t)] += level + extra;
        level += 0.02;
        ++t;
        if (t >= n) break;
      }
      next = t + gaps[event % 8];
      if (event % 5 == 0) level -= 0.02;  // undo the pair's second step later
    }
    r.intensity_v[static_cast<std::size_t>(t)] += level + extra;
  }
  return r;
}

// Step() sample by sample.
Compensation StepByStep(const std::shared_ptr<const Model>& model, const Record& rec) {
  StreamingCompensator stream(model);
  Compensation c;
  for (std::size_t t = 0; t < rec.size(); ++t) {
    const auto out = stream.Step(rec.bias_hz[t], rec.intensity_v[t]);
    c.compensated_bias_hz.push_back(out.compensated_bias_hz);
    c.predicted_drift_hz.push_back(out.predicted_drift_hz);
  }
  return c;
}

// StepBatch() over [cuts[k], cuts[k + 1]) pieces, then the rest.
Compensation InPieces(const std::shared_ptr<const Model>& model, const Record& rec,
                      const std::vector<std::size_t>& cuts) {
  StreamingCompensator stream(model);
  Compensation c;
  c.compensated_bias_hz.resize(rec.size());
  c.predicted_drift_hz.resize(rec.size());
  std::size_t t = 0;
  std::vector<std::size_t> ends = cuts;
  ends.push_back(rec.size());
  for (std::size_t end : ends) {
    end = std::min(end, rec.size());
    if (end < t) continue;
    const std::size_t len = end - t;
    stream.StepBatch(std::span(rec.bias_hz).subspan(t, len),
                     std::span(rec.intensity_v).subspan(t, len),
                     std::span(c.compensated_bias_hz).subspan(t, len),
                     std::span(c.predicted_drift_hz).subspan(t, len));
    t = end;
  }
  EXPECT_EQ(stream.samples_in_record(), static_cast<long>(rec.size()));
  return c;
}

// Cuts after every `len` samples.
std::vector<std::size_t> EveryN(std::size_t len, std::size_t n) {
  std::vector<std::size_t> cuts;
  for (std::size_t t = len; t < n; t += len) cuts.push_back(t);
  return cuts;
}

// The samples the HopFilter leaves undecided when pushed (hop candidates).
std::vector<std::size_t> Candidates(const Model& m, const Record& rec) {
  HopFilter filter(m.hops.rule);
  std::vector<std::size_t> out;
  HopSample decided[2];
  for (std::size_t t = 0; t < rec.size(); ++t) {
    filter.Push(m.normaliser.NormaliseIntensity(rec.intensity_v[t]), decided);
    if (filter.pending()) out.push_back(t);
  }
  return out;
}

void ExpectBitEqual(const Compensation& expected, const Compensation& got,
                    const std::string& what) {
  ASSERT_EQ(expected.predicted_drift_hz.size(), got.predicted_drift_hz.size()) << what;
  for (std::size_t t = 0; t < expected.predicted_drift_hz.size(); ++t) {
    ASSERT_TRUE(BitEqual(expected.predicted_drift_hz[t], got.predicted_drift_hz[t]))
        << what << " sample " << t;
    ASSERT_TRUE(BitEqual(expected.compensated_bias_hz[t], got.compensated_bias_hz[t]))
        << what << " sample " << t;
  }
}

// The hop path's blocks in awkward splits: pieces of exactly a block, one
// short and one past, half a block (the scalar threshold), pieces that end
// right on a hop candidate (left pending across the call) or right after
// it, all on a record whose candidates fall at every position of a block.
TEST(CompensatorTest, HopTrackingStepBatchInAwkwardPiecesIsBitIdenticalToStep) {
  constexpr std::size_t kBlock = BlockEvaluator::kBlockSize;
  const Record dense = DenselyHoppingRecord(4000);
  for (bool anchored : {false, true}) {
    for (std::vector<int> hidden : {std::vector<int>{5}, std::vector<int>{20}}) {
      Model m = testing::HopModel(hidden, 3, 17);
      m.anchored = anchored;
      auto model = std::make_shared<const Model>(std::move(m));
      for (const Record& rec : {testing::HoppingRecord(3000), dense}) {
        const Compensation expected = StepByStep(model, rec);
        ExpectBitEqual(expected, CompensateRecord(*model, rec), "whole record");
        for (std::size_t len : {kBlock, kBlock - 1, kBlock + 1, kBlock / 2, kBlock / 2 - 1,
                                2 * kBlock, std::size_t{1000}}) {
          ExpectBitEqual(expected, InPieces(model, rec, EveryN(len, rec.size())),
                         "pieces of " + std::to_string(len));
        }
        const std::vector<std::size_t> candidates = Candidates(*model, rec);
        ASSERT_GE(candidates.size(), 5u);
        // Cut right after a candidate (it ends the piece undecided), right
        // before it, and with at least half a block in between.
        for (std::size_t shift : {1, 0, 2}) {
          std::vector<std::size_t> cuts;
          for (std::size_t c : candidates) {
            if (cuts.empty() || c + shift >= cuts.back() + kBlock / 2) cuts.push_back(c + shift);
          }
          ExpectBitEqual(expected, InPieces(model, rec, cuts),
                         "cut at candidates + " + std::to_string(shift));
        }
      }
    }
  }
}

// The dense record really puts a candidate on every position of a block
// and one right before a full block, so the test above covers them.
TEST(CompensatorTest, DenselyHoppingRecordHasCandidatesEverywhereInABlock) {
  constexpr std::size_t kBlock = BlockEvaluator::kBlockSize;
  const Model m = testing::HopModel({5}, 1, 3);
  const Record rec = DenselyHoppingRecord(4000);
  std::vector<bool> seen(kBlock, false);
  int consecutive = 0;
  const std::vector<std::size_t> candidates = Candidates(m, rec);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    seen[candidates[k] % kBlock] = true;
    if (k > 0 && candidates[k] == candidates[k - 1] + 1) ++consecutive;
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), static_cast<long>(kBlock));
  EXPECT_GT(consecutive, 10);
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
  const auto norm = [&](std::size_t t) {
    return m.normaliser.NormaliseIntensity(rec.intensity_v[t]);
  };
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
