// Wall time of the trainers on 10,000 samples of a smooth target with
// noise, 3x5x1:
//   * traingdx, MATLAB defaults, 1000 epochs (its default limit);
//   * trainlm, MATLAB defaults, until perf is within 2 % of the noise floor
//     (the noise variance, the best any model can do), and per 100 epochs.
//
//   build/bench/train_bench --benchmark_min_time=2

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "benchmark/benchmark.h"
#include "core/nn/network.h"
#include "core/nn/uniform_random.h"
#include "core/train/dataset.h"
#include "core/train/traingdx.h"
#include "core/train/trainlm.h"

namespace gyrocomp {
namespace {

// With --benchmark_repetitions=N, also report the fastest repetition: on a
// shared machine the minimum is the least disturbed measurement.
double Fastest(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

constexpr Eigen::Index kSamples = 10000;
// Uniform noise of half-width 0.03: variance 0.03^2 / 3.
constexpr double kNoise = 0.03;
constexpr double kNoiseVariance = kNoise * kNoise / 3.0;

const Dataset& TrainingSet() {
  static const Dataset* const data = [] {
    SplitMix64 random(1);
    auto* d =
        new Dataset{Eigen::MatrixXd(3, kSamples), Eigen::VectorXd(kSamples)};
    for (Eigen::Index i = 0; i < kSamples; ++i) {
      for (int k = 0; k < 3; ++k) d->x(k, i) = random.NextSymmetricUnit();
      d->y[i] = 0.5 * std::sin(2.0 * d->x(0, i)) +
                0.3 * d->x(1, i) * d->x(2, i) +
                kNoise * random.NextSymmetricUnit();
    }
    return d;
  }();
  return *data;
}

void Report(benchmark::State& state, const TrainResult& r) {
  state.counters["epochs"] = r.epochs;
  state.counters["perf"] = r.train_perf;
  state.counters["perf_over_floor"] = r.train_perf / kNoiseVariance;
}

void BM_TrainGdx1000Epochs(benchmark::State& state) {
  const Dataset& train = TrainingSet();
  const Network initial = Network::CreateRandom({3, 5, 1}, 1).value();
  for (auto _ : state) {
    absl::StatusOr<TrainResult> r =
        TrainGdx(initial, train, nullptr, GdxOptions{});
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    Report(state, *r);
  }
}
BENCHMARK(BM_TrainGdx1000Epochs)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Fastest);

// Seeds 1..4 reach the floor in 178, 186, 222 and 143 epochs on this data.
void BM_TrainLmToNoiseFloor(benchmark::State& state) {
  const Dataset& train = TrainingSet();
  const Network initial =
      Network::CreateRandom({3, 5, 1}, state.range(0)).value();
  LmOptions options;
  options.goal = 1.02 * kNoiseVariance;
  for (auto _ : state) {
    absl::StatusOr<TrainResult> r = TrainLm(initial, train, nullptr, options);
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
    absl::StatusOr<TrainResult> r = TrainLm(initial, train, nullptr, options);
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    Report(state, *r);
  }
}
BENCHMARK(BM_TrainLm100Epochs)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", Fastest);

}  // namespace
}  // namespace gyrocomp
