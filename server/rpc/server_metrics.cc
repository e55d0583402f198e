#include "server/rpc/server_metrics.h"

#include <unistd.h>

#include <fstream>

#include "absl/status/status.h"
#include "server/metrics/text_exposition.h"

namespace gyrocomp {
namespace {

using Type = TextExposition::Type;

constexpr const char* kStreamNames[] = {"Train", "Compensate", "Evaluate"};

// "/gyrocomp.v1.Compensation/Compensate" -> service and method labels.
TextExposition::Labels MethodLabels(const std::string& full_name) {
  const std::size_t slash = full_name.rfind('/');
  if (slash == std::string::npos) return {{"service", ""}, {"method", full_name}};
  const std::size_t start = full_name.empty() || full_name[0] != '/' ? 0 : 1;
  return {{"service", full_name.substr(start, slash - start)},
          {"method", full_name.substr(slash + 1)}};
}

std::string CodeName(int code) {
  return absl::StatusCodeToString(static_cast<absl::StatusCode>(code));
}

// Resident set size from /proc/self/statm (pages), bytes; 0 if unreadable.
double ResidentBytes() {
  std::ifstream statm("/proc/self/statm");
  long long total_pages = 0, resident_pages = 0;
  if (!(statm >> total_pages >> resident_pages)) return 0.0;
  return static_cast<double>(resident_pages) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace

ServerMetrics::Method& ServerMetrics::ForMethod(const std::string& full_name) {
  std::lock_guard<std::mutex> lock(methods_mu_);
  std::unique_ptr<Method>& method = methods_[full_name];
  if (method == nullptr) method = std::make_unique<Method>();
  return *method;
}

ServerMetrics::OpenStream::OpenStream(ServerMetrics* metrics, Stream kind)
    : gauge_(&metrics->open_streams_[static_cast<int>(kind)]) {
  gauge_->fetch_add(1, std::memory_order_relaxed);
}

ServerMetrics::OpenStream::~OpenStream() { gauge_->fetch_sub(1, std::memory_order_relaxed); }

std::int64_t ServerMetrics::open_streams(Stream kind) const {
  return open_streams_[static_cast<int>(kind)].load(std::memory_order_relaxed);
}

std::string ServerMetrics::Render(const Engine& engine, ModelRegistry& registry) const {
  TextExposition out;
  {
    std::lock_guard<std::mutex> lock(methods_mu_);
    out.Family("gyrocomp_rpc_calls_total", Type::kCounter,
               "Finished calls by service, method and status code.");
    for (const auto& [name, method] : methods_) {
      for (int code = 0; code < StatusCodeCounts::kNumCodes; ++code) {
        const std::uint64_t n = method->calls.count(code);
        if (n == 0) continue;
        TextExposition::Labels labels = MethodLabels(name);
        labels.emplace_back("code", CodeName(code));
        out.Sample("gyrocomp_rpc_calls_total", labels, static_cast<double>(n));
      }
    }
    out.Family("gyrocomp_rpc_errors_total", Type::kCounter,
               "Finished calls whose status code is not OK, by service and method.");
    for (const auto& [name, method] : methods_) {
      std::uint64_t errors = 0;
      for (int code = 1; code < StatusCodeCounts::kNumCodes; ++code) {
        errors += method->calls.count(code);
      }
      out.Sample("gyrocomp_rpc_errors_total", MethodLabels(name), static_cast<double>(errors));
    }
    out.Family("gyrocomp_rpc_duration_seconds", Type::kHistogram,
               "Call duration from arrival to status, by service and method.");
    for (const auto& [name, method] : methods_) {
      out.HistogramSeries("gyrocomp_rpc_duration_seconds", MethodLabels(name),
                          method->latency_s.snapshot());
    }
    out.Family("gyrocomp_rpc_in_flight", Type::kGauge,
               "Calls started and not yet finished, by service and method.");
    for (const auto& [name, method] : methods_) {
      out.Sample("gyrocomp_rpc_in_flight", MethodLabels(name),
                 static_cast<double>(method->in_flight.load(std::memory_order_relaxed)));
    }
  }

  out.Family("gyrocomp_open_streams", Type::kGauge,
             "Train, Compensate and Evaluate streams whose server side still exists.");
  for (int kind = 0; kind < 3; ++kind) {
    out.Sample("gyrocomp_open_streams", {{"kind", kStreamNames[kind]}},
               static_cast<double>(open_streams_[kind].load(std::memory_order_relaxed)));
  }
  out.Family("gyrocomp_samples_compensated_total", Type::kCounter,
             "Samples answered by Compensate streams.");
  out.Sample("gyrocomp_samples_compensated_total", {},
             static_cast<double>(samples_compensated_.load(std::memory_order_relaxed)));

  out.Family("gyrocomp_training_queue_depth", Type::kGauge, "Trainings waiting for a worker.");
  out.Sample("gyrocomp_training_queue_depth", {}, static_cast<double>(engine.trainings_queued()));
  out.Family("gyrocomp_trainings_running", Type::kGauge, "Trainings running on a worker now.");
  out.Sample("gyrocomp_trainings_running", {}, static_cast<double>(engine.trainings_running()));
  const TrainingStats& training = engine.training_stats();
  out.Family("gyrocomp_trainings_total", Type::kCounter, "Finished trainings by status code.");
  for (int code = 0; code < StatusCodeCounts::kNumCodes; ++code) {
    const std::uint64_t n = training.outcomes.count(code);
    if (n > 0)
      out.Sample("gyrocomp_trainings_total", {{"code", CodeName(code)}}, static_cast<double>(n));
  }
  out.Family("gyrocomp_training_duration_seconds", Type::kHistogram,
             "Training duration from queueing to its end.");
  out.HistogramSeries("gyrocomp_training_duration_seconds", {}, training.duration_s.snapshot());

  const ModelCache::Stats cache = engine.cache_stats();
  out.Family("gyrocomp_model_cache_hits_total", Type::kCounter,
             "Model loads answered from the decoded-model cache.");
  out.Sample("gyrocomp_model_cache_hits_total", {}, static_cast<double>(cache.hits));
  out.Family("gyrocomp_model_cache_misses_total", Type::kCounter,
             "Model loads that read and decoded the registry's bytes.");
  out.Sample("gyrocomp_model_cache_misses_total", {}, static_cast<double>(cache.misses));
  out.Family("gyrocomp_model_cache_entries", Type::kGauge, "Decoded models held in the cache.");
  out.Sample("gyrocomp_model_cache_entries", {}, static_cast<double>(cache.size));

  // A registry that cannot answer now leaves its families without samples.
  const absl::StatusOr<RegistrySize> size = registry.Size();
  out.Family("gyrocomp_registry_size_bytes", Type::kGauge,
             "Bytes the registry occupies: the SQLite database file (db) and its write-ahead "
             "log (wal), or the registry tables on PostgreSQL (db).");
  if (size.ok()) {
    for (const auto& [part, bytes] : size->bytes) {
      out.Sample("gyrocomp_registry_size_bytes", {{"file", part}}, static_cast<double>(bytes));
    }
  }
  out.Family("gyrocomp_registry_gyros", Type::kGauge, "Gyros in the registry.");
  if (size.ok()) out.Sample("gyrocomp_registry_gyros", {}, static_cast<double>(size->gyros));
  out.Family("gyrocomp_registry_versions", Type::kGauge,
             "Model versions in the registry (not counting deleted ones).");
  if (size.ok()) out.Sample("gyrocomp_registry_versions", {}, static_cast<double>(size->versions));

  out.Family("process_resident_memory_bytes", Type::kGauge, "Resident memory size in bytes.");
  out.Sample("process_resident_memory_bytes", {}, ResidentBytes());
  return out.text();
}

}  // namespace gyrocomp
