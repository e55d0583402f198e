// A Compensate stream's session with and without a shadow version
// (server/engine/shadow_runner.h): the shadow's cost per sample is one more
// live-path model evaluation plus the comparison's sums. Both arms in one
// run:
//
//   build/bench/shadow_session_bench

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "core/model/model_codec.h"
#include "core/train/recipe_options.h"
#include "registry/sqlite_registry.h"
#include "server/engine/compensation_session.h"
#include "server/engine/shadow_recorder.h"
#include "sim/fixtures/models.h"

namespace gyrocomp {
namespace {

std::shared_ptr<const Model> OeHopModel(std::uint64_t seed) {
  const Recipe oe = RecipeFromSpec("oe").value();
  Model m = testing::HopModel(oe.hidden, oe.ensemble, seed);
  m.anchored = oe.anchored;
  return std::make_shared<const Model>(std::move(m));
}

// arg shadow:0 the session alone, shadow:1 with a shadow version recording
// into a ShadowRecorder over a SQLite registry in a temp directory; the
// shadow has the primary's weights, so its model costs the same.
void BM_SessionBatch1000(benchmark::State& state) {
  const bool with_shadow = state.range(0) != 0;
  char dir_template[] = "/tmp/gyrocomp-shadow-bench-XXXXXX";
  const std::string dir = mkdtemp(dir_template);
  auto registry = OpenSqliteRegistry(dir + "/r.db");
  if (!registry.ok()) {
    state.SkipWithError("cannot open a registry");
    return;
  }
  NewModelVersion v;
  v.serial = "BENCH";
  v.model_bytes = EncodeModel(*OeHopModel(3));
  v.recipe = "oe";
  v.report_json = "{}";
  v.data_fingerprint = std::string(64, '0');
  if (!(*registry)->PutVersion(v).ok()) {
    state.SkipWithError("cannot store a version");
    return;
  }
  auto recorder = std::make_unique<ShadowRecorder>(registry->get(), absl::Seconds(2));
  StreamLimits limits;
  limits.max_records = std::int64_t{1} << 40;  // a new record every 10 batches
  auto session =
      std::make_unique<CompensationSession>("BENCH", 1, "version 1", OeHopModel(3), limits);
  if (with_shadow) {
    session->AttachShadow(
        ShadowModel{.version = 2, .resolved_from = "alias candidate", .model = OeHopModel(3)},
        recorder.get(), 4096);
  }
  const Record rec = testing::HoppingRecord(10000);
  std::vector<double> comp(rec.size()), drift(rec.size());
  std::vector<std::uint32_t> flags(rec.size());
  constexpr std::size_t kBatch = 1000;
  std::size_t t = 0;
  std::uint32_t record = 0;
  for (auto _ : state) {
    SampleBatchView batch;
    batch.record_index = record;
    batch.t_s = std::span(rec.t_s).subspan(t, kBatch);
    batch.bias_hz = std::span(rec.bias_hz).subspan(t, kBatch);
    batch.intensity_v = std::span(rec.intensity_v).subspan(t, kBatch);
    if (!session
             ->Process(batch, std::span(comp).subspan(t, kBatch),
                       std::span(drift).subspan(t, kBatch), std::span(flags).subspan(t, kBatch))
             .ok()) {
      state.SkipWithError("Process failed");
      break;
    }
    benchmark::DoNotOptimize(comp.data());
    t += kBatch;
    if (t == rec.size()) {
      t = 0;
      ++record;  // the next record, so t_s restarts legitimately
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kBatch));
  session.reset();
  recorder.reset();
  registry->reset();
  std::system(("rm -rf " + dir).c_str());
}
BENCHMARK(BM_SessionBatch1000)->ArgNames({"shadow"})->Arg(0)->Arg(1);

}  // namespace
}  // namespace gyrocomp
