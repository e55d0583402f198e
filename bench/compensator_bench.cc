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
#include "core/train/recipe_options.h"
#include "sim/fixtures/models.h"

namespace gyrocomp {
namespace {

std::shared_ptr<const Model> BenchModel(bool anchored, int members) {
  Model m = testing::RandomModel({5}, members, 3);
  m.anchored = anchored;
  return std::make_shared<const Model>(std::move(m));
}

void BM_StreamingStep(benchmark::State& state) {
  auto model = BenchModel(state.range(0) != 0, static_cast<int>(state.range(1)));
  const Record rec = testing::SmoothRecord(4096);
  StreamingCompensator stream(model);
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

}  // namespace
}  // namespace gyrocomp
