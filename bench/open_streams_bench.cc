// The Live tap's cost on a Compensate stream: compensating one batch
// (StreamingCompensator::StepBatch, what CompensationSession::Process runs)
// with and without OpenStreams::Stream::Publish of its output, for the
// smallest model (3x5x1, where the tap weighs most) and batch sizes a bench
// sends at 1 kHz (10 samples every 10 ms ... 1,000 every second).
//
//   build/bench/open_streams_bench

#include <memory>
#include <vector>

#include "benchmark/benchmark.h"
#include "core/model/compensator.h"
#include "server/engine/open_streams.h"
#include "sim/fixtures/models.h"

namespace gyrocomp {
namespace {

void CompensateBatches(benchmark::State& state, bool tap) {
  Model m = testing::RandomModel({5}, 1, 3);
  auto model = std::make_shared<const Model>(std::move(m));
  const auto batch = static_cast<std::size_t>(state.range(0));
  const Record rec = testing::SmoothRecord(100000);
  std::vector<double> comp(batch), drift(batch);
  const std::vector<std::uint32_t> flags(batch, 0);
  StreamingCompensator stream(model);
  OpenStreams streams;
  OpenStreams::Handle handle = streams.Open("BENCH", 1, "bench");
  std::size_t at = 0;
  for (auto _ : state) {
    if (at + batch > rec.size()) {
      at = 0;
      stream.StartRecord();
    }
    const std::span<const double> bias(rec.bias_hz.data() + at, batch);
    stream.StepBatch(bias, {rec.intensity_v.data() + at, batch}, comp, drift);
    if (tap) handle.get()->Publish({rec.t_s.data() + at, batch}, bias, comp, flags, {});
    benchmark::DoNotOptimize(comp.data());
    at += batch;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(batch));
}

void BM_CompensateBatch(benchmark::State& state) { CompensateBatches(state, false); }
void BM_CompensateBatchWithTap(benchmark::State& state) { CompensateBatches(state, true); }
BENCHMARK(BM_CompensateBatch)->ArgName("batch")->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_CompensateBatchWithTap)->ArgName("batch")->Arg(10)->Arg(100)->Arg(1000);

}  // namespace
}  // namespace gyrocomp
