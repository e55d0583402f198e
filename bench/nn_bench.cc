// Throughput of the network: one sample at a time (the per-sample
// compensation path), whole batches (evaluation, training), and the
// derivatives the trainers need per epoch.
//
//   build/bench/nn_bench --benchmark_min_time=0.5

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "benchmark/benchmark.h"
#include "core/nn/derivatives.h"
#include "core/nn/network.h"
#include "core/nn/uniform_random.h"

namespace gyrocomp {
namespace {

// With --benchmark_repetitions=N, also report the fastest repetition: on a
// shared machine the minimum is the least disturbed measurement.
double Fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

constexpr Eigen::Index kBatch = 10000;

std::vector<int> Shape(int which) {
  return which == 0 ? std::vector<int>{3, 5, 1} : std::vector<int>{3, 2, 3, 1};
}

Eigen::MatrixXd Inputs(Eigen::Index n) {
  SplitMix64 random(1);
  Eigen::MatrixXd x(3, n);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = random.NextSymmetricUnit();
  return x;
}

Eigen::VectorXd Targets(const Eigen::MatrixXd& x) {
  Eigen::VectorXd y(x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    y[i] = 0.5 * std::sin(2.0 * x(0, i)) + 0.3 * x(1, i) * x(2, i);
  }
  return y;
}

void BM_Forward(benchmark::State& state) {
  const Network net = Network::CreateRandom(Shape(state.range(0)), 7).value();
  const Eigen::MatrixXd x = Inputs(1024);
  Eigen::Index i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(net.Forward({x.col(i).data(), 3}));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Forward)->ArgName("shape")->Arg(0)->Arg(1)->ComputeStatistics("min", Fastest);

void BM_ForwardBatch(benchmark::State& state) {
  const Network net = Network::CreateRandom(Shape(state.range(0)), 7).value();
  const Eigen::MatrixXd x = Inputs(kBatch);
  for (auto _ : state) {
    benchmark::DoNotOptimize(net.ForwardBatch(x).data());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_ForwardBatch)->ArgName("shape")->Arg(0)->Arg(1)->ComputeStatistics("min", Fastest);

void BM_MseGradient(benchmark::State& state) {
  const Network net = Network::CreateRandom(Shape(state.range(0)), 7).value();
  const Eigen::MatrixXd x = Inputs(kBatch);
  const Eigen::VectorXd y = Targets(x);
  Eigen::VectorXd gradient;
  for (auto _ : state) {
    benchmark::DoNotOptimize(MeanSquaredErrorGradient(net, x, y, &gradient));
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_MseGradient)->ArgName("shape")->Arg(0)->Arg(1)->ComputeStatistics("min", Fastest);

void BM_NormalEquations(benchmark::State& state) {
  const Network net = Network::CreateRandom(Shape(state.range(0)), 7).value();
  const Eigen::MatrixXd x = Inputs(kBatch);
  const Eigen::VectorXd y = Targets(x);
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jte;
  for (auto _ : state) {
    benchmark::DoNotOptimize(NormalEquations(net, x, y, &jtj, &jte));
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_NormalEquations)->ArgName("shape")->Arg(0)->Arg(1)->ComputeStatistics("min", Fastest);

}  // namespace
}  // namespace gyrocomp
