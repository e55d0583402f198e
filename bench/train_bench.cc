// Wall time of the trainers on 10,000 samples of a smooth target with
// noise, 3x5x1:
//   * traingdx, MATLAB defaults, 1000 epochs (its default limit);
//   * trainlm, MATLAB defaults, until perf is within 2 % of the noise floor
//     (the noise variance, the best any model can do), and per 100 epochs.
//
//   build/bench/train_bench --benchmark_min_time=2

#include <algorithm>
#include <cstdint>
#include <vector>

#include "bench/synthetic_dataset.h"
#include "benchmark/benchmark.h"
#include "core/nn/network.h"
#include "core/train/dataset.h"
#include "core/train/traingdx.h"
#include "core/train/trainlm.h"

namespace gyrocomp {
namespace {

// With --benchmark_repetitions=N, also report the fastest repetition: on a
// shared machine the minimum is the least disturbed measurement.
double Fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

constexpr double kNoiseVariance = bench::kSyntheticNoiseVariance;

const Dataset& TrainingSet() {
  static const Dataset* const data = new Dataset(bench::SyntheticDataset());
  return *data;
}

void Report(benchmark::State& state, const TrainerResult& r) {
  state.counters["epochs"] = r.epochs;
  state.counters["perf"] = r.train_perf;
  state.counters["perf_over_floor"] = r.train_perf / kNoiseVariance;
}

void BM_TrainGdx1000Epochs(benchmark::State& state) {
  const Dataset& train = TrainingSet();
  const Network initial = Network::CreateRandom({3, 5, 1}, 1).value();
  for (auto _ : state) {
    absl::StatusOr<TrainerResult> r = TrainGdx(initial, train, nullptr, GdxOptions{});
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    Report(state, *r);
  }
}
BENCHMARK(BM_TrainGdx1000Epochs)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", Fastest);

// Seeds 1..4 reach the floor in 178, 186, 222 and 143 epochs on this data.
void BM_TrainLmToNoiseFloor(benchmark::State& state) {
  const Dataset& train = TrainingSet();
  const Network initial = Network::CreateRandom({3, 5, 1}, state.range(0)).value();
  LmOptions options;
  options.goal = 1.02 * kNoiseVariance;
  for (auto _ : state) {
    absl::StatusOr<TrainerResult> r = TrainLm(initial, train, nullptr, options);
    if (!r.ok() || r->stop_reason != StopReason::kGoal) {
      state.SkipWithError("trainlm did not reach the noise floor");
      return;
    }
    Report(state, *r);
  }
}
BENCHMARK(BM_TrainLmToNoiseFloor)
    ->ArgName("seed")
    ->DenseRange(1, 4)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Fastest);

void BM_TrainLm100Epochs(benchmark::State& state) {
  const Dataset& train = TrainingSet();
  const Network initial = Network::CreateRandom({3, 5, 1}, 1).value();
  LmOptions options;
  options.epochs = 100;
  for (auto _ : state) {
    absl::StatusOr<TrainerResult> r = TrainLm(initial, train, nullptr, options);
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    Report(state, *r);
  }
}
BENCHMARK(BM_TrainLm100Epochs)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", Fastest);

}  // namespace
}  // namespace gyrocomp
