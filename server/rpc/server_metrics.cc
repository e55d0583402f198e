#include "server/rpc/server_metrics.h"

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "server/metrics/histogram.h"
#include "server/metrics/metric_families.h"
#include "server/metrics/process_metrics.h"
#include "version/version.h"

namespace gyrocomp {
namespace {

constexpr const char* kStreamNames[] = {"Train", "Compensate", "Evaluate"};

// "/gyrocomp.v1.Compensation/Compensate" -> grpc_service and grpc_method.
std::map<std::string, std::string> MethodLabels(const std::string& full_name,
                                                const std::string& grpc_type) {
  const std::size_t slash = full_name.rfind('/');
  if (slash == std::string::npos) {
    return {{"grpc_type", grpc_type}, {"grpc_service", ""}, {"grpc_method", full_name}};
  }
  const std::size_t start = full_name.empty() || full_name[0] != '/' ? 0 : 1;
  return {{"grpc_type", grpc_type},
          {"grpc_service", full_name.substr(start, slash - start)},
          {"grpc_method", full_name.substr(slash + 1)}};
}

std::string CodeName(int code) {
  return absl::StatusCodeToString(static_cast<absl::StatusCode>(code));
}

// grpc_code values as gRPC dashboards expect them (grpc-go's
// codes.Code.String(), which go-grpc-prometheus writes).
constexpr const char* kGrpcCodeNames[StatusCodeCounts::kNumCodes] = {
    "OK",       "Canceled",       "Unknown",          "InvalidArgument",   "DeadlineExceeded",
    "NotFound", "AlreadyExists",  "PermissionDenied", "ResourceExhausted", "FailedPrecondition",
    "Aborted",  "OutOfRange",     "Unimplemented",    "Internal",          "Unavailable",
    "DataLoss", "Unauthenticated"};

}  // namespace

ServerMetrics::ServerMetrics()
    : registry_(std::make_shared<prometheus::Registry>()),
      started_family_(prometheus::BuildCounter()
                          .Name("grpc_server_started_total")
                          .Help("Total number of RPCs started on the server.")
                          .Register(*registry_)),
      handled_family_(prometheus::BuildCounter()
                          .Name("grpc_server_handled_total")
                          .Help("Total number of RPCs completed on the server, regardless of "
                                "success or failure.")
                          .Register(*registry_)),
      errors_family_(prometheus::BuildCounter()
                         .Name("gyrocomp_rpc_errors_total")
                         .Help("Finished calls whose status code is not OK.")
                         .Register(*registry_)),
      handling_family_(prometheus::BuildHistogram()
                           .Name("grpc_server_handling_seconds")
                           .Help("Histogram of response latency (seconds) of gRPC that had been "
                                 "application-level handled by the server.")
                           .Register(*registry_)),
      in_flight_family_(prometheus::BuildGauge()
                            .Name("gyrocomp_rpc_in_flight")
                            .Help("Calls started and not yet finished.")
                            .Register(*registry_)) {}

void ServerMetrics::Method::Handled(int code, double duration_s) {
  if (code < 0 || code >= StatusCodeCounts::kNumCodes) {
    code = static_cast<int>(absl::StatusCode::kUnknown);
  }
  std::atomic<prometheus::Counter*>& slot = handled_[static_cast<std::size_t>(code)];
  prometheus::Counter* counter = slot.load(std::memory_order_acquire);
  if (counter == nullptr) {
    std::map<std::string, std::string> labels = labels_;
    labels.emplace("grpc_code", kGrpcCodeNames[code]);
    counter = &metrics_->handled_family_.Add(labels);
    slot.store(counter, std::memory_order_release);
  }
  counter->Increment();
  if (code != 0) errors_->Increment();
  handling_s_->Observe(duration_s);
}

ServerMetrics::Method& ServerMetrics::ForMethod(const std::string& full_name,
                                                const std::string& grpc_type) {
  std::lock_guard<std::mutex> lock(methods_mu_);
  std::unique_ptr<Method>& method = methods_[grpc_type + " " + full_name];
  if (method == nullptr) {
    method = std::make_unique<Method>();
    method->metrics_ = this;
    method->labels_ = MethodLabels(full_name, grpc_type);
    method->started_ = &started_family_.Add(method->labels_);
    method->errors_ = &errors_family_.Add(method->labels_);
    method->in_flight_ = &in_flight_family_.Add(method->labels_);
    method->handling_s_ = &handling_family_.Add(method->labels_, Histogram::LatencyBoundsS());
  }
  return *method;
}

ServerMetrics::OpenStream::OpenStream(ServerMetrics* metrics, Stream kind)
    : gauge_(&metrics->open_streams_[static_cast<int>(kind)]) {
  gauge_->fetch_add(1, std::memory_order_relaxed);
}

void ServerMetrics::OpenStream::Close() {
  if (gauge_ == nullptr) return;
  gauge_->fetch_sub(1, std::memory_order_relaxed);
  gauge_ = nullptr;
}

std::int64_t ServerMetrics::open_streams(Stream kind) const {
  return open_streams_[static_cast<int>(kind)].load(std::memory_order_relaxed);
}

std::string ServerMetrics::Render(Engine& engine) const {
  std::vector<prometheus::MetricFamily> families = registry_->Collect();
  MetricFamilies out;

  out.Gauge("gyrocomp_build_info",
            "Always 1; the labels name the build: version (CMake project version), "
            "revision (git describe) and build type.")
      .Sample(
          {{"version", ProjectVersion()}, {"revision", GitRevision()}, {"build_type", BuildType()}},
          1);

  out.Gauge("gyrocomp_open_streams",
            "Train, Compensate and Evaluate streams whose server side still exists.");
  for (int kind = 0; kind < 3; ++kind) {
    out.Sample({{"kind", kStreamNames[kind]}},
               static_cast<double>(open_streams_[kind].load(std::memory_order_relaxed)));
  }
  out.Counter("gyrocomp_samples_compensated_total", "Samples answered by Compensate streams.")
      .Sample({}, static_cast<double>(samples_compensated_.load(std::memory_order_relaxed)));

  const std::map<std::string, AlarmHub::SerialCounts> alarms = engine.alarms().Counts();
  out.Counter("gyrocomp_compensation_alarms_total",
              "Drift alarms raised by Compensate streams, per serial: the model no longer "
              "predicts the gyro's drift (docs/API.md \"Drift alarms\").");
  for (const auto& [serial, counts] : alarms) {
    if (counts.raised > 0) out.Sample({{"serial", serial}}, static_cast<double>(counts.raised));
  }
  out.Gauge("gyrocomp_compensation_alarm_active",
            "Open Compensate streams of the serial whose drift alarm is raised now.");
  for (const auto& [serial, counts] : alarms) {
    out.Sample({{"serial", serial}}, static_cast<double>(counts.alarmed_streams));
  }

  out.Gauge("gyrocomp_training_queue_depth", "Trainings waiting for a worker.")
      .Sample({}, static_cast<double>(engine.training().queued()));
  out.Gauge("gyrocomp_training_queue_capacity",
            "Trainings that may wait (--training-queue); one more is RESOURCE_EXHAUSTED.")
      .Sample({}, static_cast<double>(engine.options().training_queue));
  out.Gauge("gyrocomp_trainings_running", "Trainings running on a worker now.")
      .Sample({}, static_cast<double>(engine.training().running()));
  const TrainingStats& training = engine.training().stats();
  out.Counter("gyrocomp_trainings_total", "Finished trainings by status code.");
  for (int code = 0; code < StatusCodeCounts::kNumCodes; ++code) {
    const std::uint64_t n = training.outcomes.count(code);
    if (n > 0) out.Sample({{"code", CodeName(code)}}, static_cast<double>(n));
  }
  out.Histogram("gyrocomp_training_duration_seconds", "Training duration from queueing to its end.")
      .Series({}, training.duration_s.snapshot());

  const ModelCache::Stats cache = engine.models().cache_stats();
  out.Counter("gyrocomp_model_cache_hits_total",
              "Model loads answered from the decoded-model cache.")
      .Sample({}, static_cast<double>(cache.hits));
  out.Counter("gyrocomp_model_cache_misses_total",
              "Model loads that read and decoded the registry's bytes.")
      .Sample({}, static_cast<double>(cache.misses));
  out.Gauge("gyrocomp_model_cache_entries", "Decoded models held in the cache.")
      .Sample({}, static_cast<double>(cache.size));

  out.Gauge("gyrocomp_registry_up",
            "1 while the registry answers the server's health probe, 0 while it cannot be "
            "reached (the health service then says NOT_SERVING).");
  if (registry_up_) out.Sample({}, registry_up_() ? 1 : 0);
  // A registry that cannot answer now leaves its families without samples.
  const absl::StatusOr<RegistrySize> size = engine.models().registry().Size();
  out.Gauge("gyrocomp_registry_size_bytes",
            "Bytes the registry occupies: the SQLite database file (db) and its write-ahead "
            "log (wal), or the registry tables on PostgreSQL (db).");
  if (size.ok()) {
    for (const auto& [part, bytes] : size->bytes) {
      out.Sample({{"file", part}}, static_cast<double>(bytes));
    }
  }
  out.Gauge("gyrocomp_registry_gyros", "Gyros in the registry.");
  if (size.ok()) out.Sample({}, static_cast<double>(size->gyros));
  out.Gauge("gyrocomp_registry_versions",
            "Model versions in the registry (not counting deleted ones).");
  if (size.ok()) out.Sample({}, static_cast<double>(size->versions));

  AppendProcessMetrics(out);
  out.AppendTo(&families);
  return SerializeText(families);
}

}  // namespace gyrocomp
