// Throughput of the data and metrics paths: CSV parse/write, Hampel
// deglitching, overlapping Allan curve and a whole-record score.
//
//   build/bench/data_bench --benchmark_min_time=0.5

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "core/data/csv.h"
#include "core/data/preprocess.h"
#include "core/data/record.h"
#include "core/metrics/allan.h"
#include "core/metrics/noise_coefficients.h"
#include "core/metrics/score.h"

namespace gyrocomp {
namespace {

Record MakeRecord(int n) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  Record r;
  r.name = "bench";
  for (int i = 0; i < n; ++i) {
    r.t_s.push_back(i);
    r.bias_hz.push_back(0.05 * std::exp(-i / 600.0) + 1e-3 * noise(rng));
    r.intensity_v.push_back(3.0 - 0.1 * std::exp(-i / 600.0) + 1e-4 * noise(rng));
    r.temperature_c.push_back(20.0 + 10.0 * (1.0 - std::exp(-i / 900.0)));
  }
  return r;
}

void BM_ParseCsv(benchmark::State& state) {
  std::ostringstream out;
  WriteCsv(out, MakeRecord(static_cast<int>(state.range(0))));
  const std::string text = out.str();
  for (auto _ : state) {
    auto records = ParseCsv(text, "bench.csv");
    benchmark::DoNotOptimize(records);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ParseCsv)->Arg(100000);

void BM_WriteCsv(benchmark::State& state) {
  const Record record = MakeRecord(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::ostringstream out;
    WriteCsv(out, record);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_WriteCsv)->Arg(100000);

void BM_HampelFilter(benchmark::State& state) {
  const Record record = MakeRecord(100000);
  const int half_window = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::vector<double> values = record.bias_hz;
    benchmark::DoNotOptimize(HampelFilter(values, half_window, 5.0));
  }
  state.SetItemsProcessed(state.iterations() * 100000);
}
BENCHMARK(BM_HampelFilter)->Arg(5)->Arg(15);

void BM_OverlappingAllanCurve(benchmark::State& state) {
  const Record record = MakeRecord(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(OverlappingAllanCurve(record.bias_hz, 1.0));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_OverlappingAllanCurve)->Arg(100000)->Arg(1000000);

// The IEEE 952 fit of a whole record's curve, uncertainties included (their
// covariance of the curve's points is most of the cost).
void BM_FitNoiseCoefficients(benchmark::State& state) {
  const Record record = MakeRecord(static_cast<int>(state.range(0)));
  const std::vector<AllanPoint> curve = OverlappingAllanCurve(record.bias_hz, 1.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(FitNoiseCoefficients(curve));
  }
}
BENCHMARK(BM_FitNoiseCoefficients)->Arg(4096)->Arg(100000)->Arg(1000000);

void BM_ScoreCompensation(benchmark::State& state) {
  const Record record = MakeRecord(static_cast<int>(state.range(0)));
  std::vector<double> compensated = record.bias_hz;
  for (std::size_t i = 0; i < compensated.size(); ++i) {
    compensated[i] -= 0.05 * std::exp(-static_cast<double>(i) / 600.0);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(ScoreCompensation(record.t_s, record.bias_hz, compensated, 0.0));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ScoreCompensation)->Arg(100000);

}  // namespace
}  // namespace gyrocomp
