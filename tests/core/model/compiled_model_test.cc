#include "core/model/compiled_model.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/model/compensator.h"
#include "core/train/fit.h"
#include "core/train/recipe.h"
#include "core/train/recipe_options.h"
#include "gtest/gtest.h"
#include "sim/fixtures/models.h"
#include "sim/simulator.h"

namespace gyrocomp {
namespace {

using Evaluation = StreamingCompensator::Evaluation;

Record Simulated(sim::Scenario scenario, std::uint64_t seed, double duration_s) {
  sim::SimOptions o;
  o.duration_s = duration_s;
  return sim::Simulate("DILAG-1002", scenario, seed, o).value().record;
}

// The default recipe trained as `gyrocomp fit` trains it, on 15 minutes of
// each scenario: 12 anchored 3x20x1 members, hop tracking, confidence.
std::shared_ptr<const Model> TrainedDefault() {
  static const auto* const model = [] {
    std::vector<Record> train;
    for (sim::Scenario s :
         {sim::Scenario::kStartup, sim::Scenario::kModeHop, sim::Scenario::kCurrentStep}) {
      train.push_back(Simulated(s, 1, 900));
    }
    return new std::shared_ptr<const Model>(std::make_shared<const Model>(
        Fit("DILAG-1002", train, RecipeFromSpec(DefaultRecipeName()).value()).value().model));
  }();
  return *model;
}

struct DriftRun {
  std::vector<double> drift_hz;
  std::vector<double> spread_hz;
};

// The record through AdvanceBatch in 1,000-sample batches, as a Compensate
// stream's live path feeds it.
DriftRun Compensate(std::shared_ptr<const Model> model, Evaluation evaluation, const Record& r) {
  StreamingCompensator c(std::move(model), evaluation);
  DriftRun run;
  run.drift_hz.resize(r.size());
  run.spread_hz.resize(r.size());
  for (std::size_t t = 0; t < r.size(); t += 1000) {
    const std::size_t n = std::min<std::size_t>(1000, r.size() - t);
    StreamingCompensator::Trace trace;
    trace.spread_hz = std::span(run.spread_hz).subspan(t, n);
    c.AdvanceBatch(std::span(r.intensity_v).subspan(t, n), std::span(run.drift_hz).subspan(t, n),
                   trace);
  }
  return run;
}

TEST(CompiledModelTest, DefaultRecipeModelRunsCompiled) {
  const auto model = TrainedDefault();
  ASSERT_EQ(model->ensemble.size(), 12u);
  ASSERT_TRUE(model->anchored);
  ASSERT_TRUE(model->hops.enabled());
  ASSERT_TRUE(model->has_confidence());
  const StreamingCompensator compiled(model);
  ASSERT_NE(compiled.compiled(), nullptr);
  EXPECT_LT(compiled.compiled()->step_error_bound(), 1e-13);
  EXPECT_EQ(StreamingCompensator(model, Evaluation::kExact).compiled(), nullptr);
  // Not anchored, or a linear member: nothing to compile.
  Model plain = testing::RandomModel({5}, 3, 1);
  EXPECT_EQ(CompiledEnsembleOf(plain), nullptr);
  plain.anchored = true;
  EXPECT_NE(CompiledEnsembleOf(plain), nullptr);
  Model linear = testing::RandomModel({}, 1, 1);
  linear.anchored = true;
  EXPECT_EQ(CompiledEnsembleOf(linear), nullptr);
}

// Streams of one model share one table; a model with other parameters gets
// its own, even while the first is held.
TEST(CompiledModelTest, EqualModelsShareTheCompiledForm) {
  Model a = testing::RandomModel({20}, 4, 3);
  a.anchored = true;
  const auto first = CompiledEnsembleOf(a);
  EXPECT_EQ(CompiledEnsembleOf(Model(a)), first);
  Model b = a;
  Eigen::VectorXd p = b.ensemble[2].params();
  p[7] += 0.5;
  b.ensemble[2].set_params(p);
  const auto other = CompiledEnsembleOf(b);
  ASSERT_NE(other, nullptr);
  EXPECT_NE(other, first);
  const double x[3] = {0.3, 0.01, 0.0};
  EXPECT_NE(other->Step(x, nullptr), first->Step(x, nullptr));
}

// The acceptance bounds on an 8-hour record (28,800 samples at 1 s, mode
// hops): the compiled drift differs from the exact one by at most 1e-6 Hz
// in any one sample's step and 1e-4 Hz accumulated, and within the stated
// bound N * span * step_error_bound() (plus the rounding of the sum).
TEST(CompiledModelTest, EightHourRecordStaysWithinTheStatedBounds) {
  const auto model = TrainedDefault();
  const Record r = Simulated(sim::Scenario::kModeHop, 1002, 8 * 3600.0);
  ASSERT_EQ(r.size(), 28800u);
  const DriftRun exact = Compensate(model, Evaluation::kExact, r);
  const DriftRun compiled = Compensate(model, Evaluation::kCompiled, r);
  const double span = model->normaliser.bias_span_hz();
  const double bound = StreamingCompensator(model).compiled()->step_error_bound();
  double worst_step = 0.0;
  double worst_drift = 0.0;
  double worst_spread = 0.0;
  for (std::size_t t = 1; t < r.size(); ++t) {
    const double step_diff = (compiled.drift_hz[t] - compiled.drift_hz[t - 1]) -
                             (exact.drift_hz[t] - exact.drift_hz[t - 1]);
    worst_step = std::max(worst_step, std::fabs(step_diff));
    const double drift_diff = std::fabs(compiled.drift_hz[t] - exact.drift_hz[t]);
    worst_drift = std::max(worst_drift, drift_diff);
    // Each step adds at most span * bound, and each of the two sums rounds
    // once per sample (|D| < 4 Hz: 2^-51 Hz a rounding).
    ASSERT_LE(drift_diff, static_cast<double>(t) * (span * bound + 2 * 0x1p-51)) << "sample " << t;
    worst_spread = std::max(worst_spread, std::fabs(compiled.spread_hz[t] - exact.spread_hz[t]));
  }
  EXPECT_LE(worst_step, 1e-6);
  EXPECT_LE(worst_drift, 1e-4);
  EXPECT_LE(std::fabs(compiled.drift_hz.back() - exact.drift_hz.back()), 1e-4);
  EXPECT_LE(worst_spread, 1e-6);
  // The drift is real (a failing compensator would pass the comparisons
  // trivially with zeros).
  EXPECT_GT(*std::max_element(exact.drift_hz.begin(), exact.drift_hz.end()) -
                *std::min_element(exact.drift_hz.begin(), exact.drift_hz.end()),
            0.01);
  EXPECT_GT(worst_drift, 0.0);  // the table is in use
  char figures[160];
  std::snprintf(figures, sizeof figures,
                "bound %.3g per step, step %.3g Hz, drift %.3g Hz, spread %.3g Hz", bound,
                worst_step, worst_drift, worst_spread);
  RecordProperty("worst_differences", figures);
}

// Streaming vs batch on the compiled form of the trained model: Step() and
// StepBatch() in pieces of every awkward size give the same bits.
TEST(CompiledModelTest, CompiledStepBatchInAnyPiecesIsBitIdenticalToStep) {
  const auto model = TrainedDefault();
  const Record r = Simulated(sim::Scenario::kModeHop, 1003, 3600.0);
  StreamingCompensator one(model);
  ASSERT_NE(one.compiled(), nullptr);
  std::vector<double> drift(r.size()), spread(r.size());
  for (std::size_t t = 0; t < r.size(); ++t) {
    drift[t] = one.Step(r.bias_hz[t], r.intensity_v[t]).predicted_drift_hz;
    spread[t] = one.drift_spread_hz();
  }
  for (std::size_t piece : {1u, 7u, 31u, 32u, 63u, 64u, 65u, 128u, 1000u, 3600u}) {
    StreamingCompensator batch(model);
    std::vector<double> comp(r.size()), out(r.size());
    for (std::size_t t = 0; t < r.size(); t += piece) {
      const std::size_t n = std::min(piece, r.size() - t);
      batch.StepBatch(std::span(r.bias_hz).subspan(t, n), std::span(r.intensity_v).subspan(t, n),
                      std::span(comp).subspan(t, n), std::span(out).subspan(t, n));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(batch.drift_spread_hz()),
                std::bit_cast<std::uint64_t>(spread[t + n - 1]))
          << "piece " << piece << " sample " << t + n - 1;
    }
    for (std::size_t t = 0; t < r.size(); ++t) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(out[t]), std::bit_cast<std::uint64_t>(drift[t]))
          << "piece " << piece << " sample " << t;
    }
  }
}

}  // namespace
}  // namespace gyrocomp
