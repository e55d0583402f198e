// Compensator speed: the per-sample streaming step (what a Compensate stream
// or a navigation computer pays per sample) and whole-record compensation.
//
//   build/bench/compensator_bench

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "benchmark/benchmark.h"
#include "core/live/drift_monitor.h"
#include "core/live/live_compensator.h"
#include "core/model/compensator.h"
#include "core/nn/compiled_ensemble.h"
#include "core/train/fit.h"
#include "core/train/recipe.h"
#include "core/train/recipe_options.h"
#include "sim/fixtures/models.h"
#include "sim/simulator.h"

namespace gyrocomp {
namespace {

std::shared_ptr<const Model> BenchModel(bool anchored, int members) {
  Model m = testing::RandomModel({5}, members, 3);
  m.anchored = anchored;
  return std::make_shared<const Model>(std::move(m));
}

// One Step() per iteration over `rec`, again from its start at its end.
void StepThrough(benchmark::State& state, StreamingCompensator& stream, const Record& rec) {
  std::size_t t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(stream.Step(rec.bias_hz[t], rec.intensity_v[t]));
    if (++t == rec.size()) {
      t = 0;
      stream.StartRecord();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_StreamingStep(benchmark::State& state) {
  auto model = BenchModel(state.range(0) != 0, static_cast<int>(state.range(1)));
  StreamingCompensator stream(model);
  StepThrough(state, stream, testing::SmoothRecord(4096));
}
BENCHMARK(BM_StreamingStep)
    ->ArgNames({"anchored", "members"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 3});

// What a Compensate stream does per batch: 1,000 samples per call, sample by
// sample through Step() (arg 0) or blockwise through StepBatch() (arg 1).
void BM_StreamingBatch1000(benchmark::State& state) {
  auto model = BenchModel(state.range(1) != 0, 1);
  const bool blockwise = state.range(0) != 0;
  const Record rec = testing::SmoothRecord(1000);
  std::vector<double> comp(rec.size()), drift(rec.size());
  StreamingCompensator stream(model);
  for (auto _ : state) {
    if (blockwise) {
      stream.StepBatch(rec.bias_hz, rec.intensity_v, comp, drift);
    } else {
      for (std::size_t t = 0; t < rec.size(); ++t) {
        const auto out = stream.Step(rec.bias_hz[t], rec.intensity_v[t]);
        comp[t] = out.compensated_bias_hz;
        drift[t] = out.predicted_drift_hz;
      }
    }
    benchmark::DoNotOptimize(comp.data());
    benchmark::DoNotOptimize(drift.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(rec.size()));
}
BENCHMARK(BM_StreamingBatch1000)
    ->ArgNames({"blockwise", "anchored"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1});

void BM_CompensateRecord(benchmark::State& state) {
  auto model = BenchModel(state.range(0) != 0, 1);
  const Record rec = testing::SmoothRecord(10000);
  for (auto _ : state) benchmark::DoNotOptimize(CompensateRecord(*model, rec));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(rec.size()));
}
BENCHMARK(BM_CompensateRecord)->ArgNames({"anchored"})->Arg(0)->Arg(1);

// The default recipe's shape (core/train/recipe.cc, `oe`, read from it: 12
// anchored 3x20x1 members) with mode-hop tracking, on a record with hops and a glitch, fed in
// 1,000-sample batches as a Compensate stream does: through Step() (arg 0)
// or StepBatch() (arg 1).
void BM_HopModelBatch1000(benchmark::State& state) {
  const Recipe oe = RecipeFromSpec("oe").value();
  Model m = testing::HopModel(oe.hidden, oe.ensemble, 3);
  m.anchored = oe.anchored;
  auto model = std::make_shared<const Model>(std::move(m));
  const bool blockwise = state.range(0) != 0;
  const Record rec = testing::HoppingRecord(10000);
  std::vector<double> comp(rec.size()), drift(rec.size());
  StreamingCompensator stream(model);
  constexpr std::size_t kBatch = 1000;
  std::size_t t = 0;
  for (auto _ : state) {
    if (blockwise) {
      stream.StepBatch(std::span(rec.bias_hz).subspan(t, kBatch),
                       std::span(rec.intensity_v).subspan(t, kBatch),
                       std::span(comp).subspan(t, kBatch), std::span(drift).subspan(t, kBatch));
    } else {
      for (std::size_t k = t; k < t + kBatch; ++k) {
        const auto out = stream.Step(rec.bias_hz[k], rec.intensity_v[k]);
        comp[k] = out.compensated_bias_hz;
        drift[k] = out.predicted_drift_hz;
      }
    }
    benchmark::DoNotOptimize(comp.data());
    benchmark::DoNotOptimize(drift.data());
    t += kBatch;
    if (t == rec.size()) {
      t = 0;
      stream.StartRecord();
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kBatch));
}
BENCHMARK(BM_HopModelBatch1000)->ArgNames({"blockwise"})->Arg(0)->Arg(1);

// The same model, record and batches through the live path
// (core/live/live_compensator.h: checks done by the caller, intensity guard,
// gap test, then the compensator's block path): what a Compensate stream
// runs now. Compare with BM_HopModelBatch1000/blockwise:1 of the same run.
// confidence:1 gives the model a confidence scale, so the members' drift
// spread is tracked and every answer carries its sigma (confidence:0 is the
// path without). monitor:1 also feeds every answer to a DriftMonitor, as a
// Compensate stream's session does (core/live/drift_monitor.h).
void BM_LiveHopModelBatch1000(benchmark::State& state) {
  const Recipe oe = RecipeFromSpec("oe").value();
  Model m = testing::HopModel(oe.hidden, oe.ensemble, 3);
  m.anchored = oe.anchored;
  const bool confidence = state.range(0) != 0;
  if (confidence) m.confidence_scale = 1.5;
  auto model = std::make_shared<const Model>(std::move(m));
  const Record rec = testing::HoppingRecord(10000);
  std::vector<double> comp(rec.size()), drift(rec.size());
  std::vector<double> sigma(confidence ? rec.size() : 0);
  std::vector<std::uint32_t> flags(rec.size());
  auto live = std::make_unique<LiveCompensator>(model);
  const bool watched = state.range(1) != 0;
  DriftMonitor monitor(model->sample_period_s);
  constexpr std::size_t kBatch = 1000;
  std::size_t t = 0;
  for (auto _ : state) {
    live->StepBatch(
        std::span(rec.t_s).subspan(t, kBatch), std::span(rec.bias_hz).subspan(t, kBatch),
        std::span(rec.intensity_v).subspan(t, kBatch), std::span(comp).subspan(t, kBatch),
        std::span(drift).subspan(t, kBatch), std::span(flags).subspan(t, kBatch),
        confidence ? std::span(sigma).subspan(t, kBatch) : std::span<double>());
    if (watched) {
      for (std::size_t i = t; i < t + kBatch; ++i) {
        benchmark::DoNotOptimize(monitor.Add(rec.t_s[i], comp[i], drift[i], flags[i]));
      }
    }
    benchmark::DoNotOptimize(comp.data());
    benchmark::DoNotOptimize(drift.data());
    t += kBatch;
    if (t == rec.size()) {
      t = 0;
      live->StartRecord();
      monitor.StartRecord();
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kBatch));
}
BENCHMARK(BM_LiveHopModelBatch1000)
    ->ArgNames({"confidence", "monitor"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1});

// A model trained with the default recipe as `gyrocomp fit` trains it (15
// minutes of each simulated scenario: 12 anchored 3x20x1 members, hop
// tracking, confidence) and a fresh 10,000 s mode-hop record of the same
// gyro, fed in 1,000-sample batches: StepBatch alone (live:0) or the live
// path with the answers' confidence (live:1, what a Compensate stream
// runs), through the exact member evaluation (compiled:0, the path before
// issue 20) or the compiled form (compiled:1, what every caller runs now).
std::shared_ptr<const Model> TrainedDefaultModel() {
  static const auto* const model = [] {
    sim::SimOptions o;
    o.duration_s = 900;
    std::vector<Record> train;
    for (sim::Scenario s :
         {sim::Scenario::kStartup, sim::Scenario::kModeHop, sim::Scenario::kCurrentStep}) {
      train.push_back(sim::Simulate("DILAG-1002", s, 1, o).value().record);
    }
    return new std::shared_ptr<const Model>(std::make_shared<const Model>(
        Fit("DILAG-1002", train, RecipeFromSpec(DefaultRecipeName()).value()).value().model));
  }();
  return *model;
}

void BM_TrainedDefaultBatch1000(benchmark::State& state) {
  const auto model = TrainedDefaultModel();
  const auto evaluation = state.range(0) != 0 ? StreamingCompensator::Evaluation::kCompiled
                                              : StreamingCompensator::Evaluation::kExact;
  const bool live_path = state.range(1) != 0;
  sim::SimOptions o;
  o.duration_s = 10000;
  const Record rec = sim::Simulate("DILAG-1002", sim::Scenario::kModeHop, 1002, o).value().record;
  std::vector<double> comp(rec.size()), drift(rec.size()), sigma(rec.size());
  std::vector<std::uint32_t> flags(rec.size());
  StreamingCompensator stream(model, evaluation);
  LiveOptions live_options;
  live_options.evaluation = evaluation;
  LiveCompensator live(model, live_options);
  constexpr std::size_t kBatch = 1000;
  std::size_t t = 0;
  for (auto _ : state) {
    const auto part = [&](auto& v) { return std::span(v).subspan(t, kBatch); };
    if (live_path) {
      live.StepBatch(std::span(rec.t_s).subspan(t, kBatch),
                     std::span(rec.bias_hz).subspan(t, kBatch),
                     std::span(rec.intensity_v).subspan(t, kBatch), part(comp), part(drift),
                     part(flags), part(sigma));
    } else {
      stream.StepBatch(std::span(rec.bias_hz).subspan(t, kBatch),
                       std::span(rec.intensity_v).subspan(t, kBatch), part(comp), part(drift));
    }
    benchmark::DoNotOptimize(comp.data());
    t += kBatch;
    if (t == rec.size()) {
      t = 0;
      stream.StartRecord();
      live.StartRecord();
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kBatch));
}
BENCHMARK(BM_TrainedDefaultBatch1000)
    ->ArgNames({"compiled", "live"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1});

// The same model one sample at a time through Step() (a lock-step stream's
// single-sample batches).
void BM_TrainedDefaultStep(benchmark::State& state) {
  const auto evaluation = state.range(0) != 0 ? StreamingCompensator::Evaluation::kCompiled
                                              : StreamingCompensator::Evaluation::kExact;
  sim::SimOptions o;
  o.duration_s = 10000;
  StreamingCompensator stream(TrainedDefaultModel(), evaluation);
  StepThrough(state, stream,
              sim::Simulate("DILAG-1002", sim::Scenario::kModeHop, 1002, o).value().record);
}
BENCHMARK(BM_TrainedDefaultStep)->ArgNames({"compiled"})->Arg(0)->Arg(1);

// Building the compiled form of the trained default model (once per model
// while a stream of it is open; CompiledEnsembleOf shares it).
void BM_CompileTrainedDefault(benchmark::State& state) {
  const auto model = TrainedDefaultModel();
  for (auto _ : state) benchmark::DoNotOptimize(CompiledEnsemble::Create(model->ensemble));
}
BENCHMARK(BM_CompileTrainedDefault)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gyrocomp
