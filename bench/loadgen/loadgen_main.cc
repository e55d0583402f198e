// gyrocomp-loadgen: load for a gyrocomp server on this machine.
//
//   gyrocomp-loadgen compensate --target 127.0.0.1:50051 --streams 64 --batch 100 --duration-s 30
//   gyrocomp-loadgen train-storm --target 127.0.0.1:50051 --trainings 40 --concurrency 20
//   gyrocomp-loadgen --tls-ca ca.pem --token "$TOKEN" compensate ...   (a TLS server with tokens)
//
// Prints one human-readable summary and, with --json, one JSON object on
// the last line. Exit code 0 when no call failed (training-storm refusals
// with RESOURCE_EXHAUSTED are expected and not failures), 1 otherwise, 2 for
// usage errors.

#include <cstdio>
#include <string>

#include "CLI/CLI.hpp"
#include "bench/loadgen/compensate_load.h"
#include "bench/loadgen/train_storm.h"

namespace {

using gyrocomp::loadgen::CompensateReport;
using gyrocomp::loadgen::LoadOptions;
using gyrocomp::loadgen::TrainStormReport;

std::string ErrorsJson(const std::map<std::string, int>& errors) {
  std::string out = "{";
  for (const auto& [code, count] : errors) {
    if (out.size() > 1) out += ",";
    out += "\"" + code + "\":" + std::to_string(count);
  }
  return out + "}";
}

// The two renderings of each report (a summary for people, one JSON line)
// take the same figures in the same order; each report's argument list is
// written once and given either format.
constexpr char kCompensateText[] =
    "compensate: %d streams x %d samples/batch, %.1f s: %lld batches, %lld samples, "
    "%.0f samples/s\n"
    "batch latency: p50 %.3f ms, p99 %.3f ms, p99.9 %.3f ms, max %.3f ms\n"
    "errors: %lld (streams failed %s, mismatched answers %lld)\n";
constexpr char kCompensateJson[] =
    "{\"mode\":\"compensate\",\"streams\":%d,\"batch_samples\":%d,\"elapsed_s\":%.3f,"
    "\"batches\":%lld,\"samples\":%lld,\"samples_per_s\":%.1f,\"p50_ms\":%.4f,"
    "\"p99_ms\":%.4f,\"p999_ms\":%.4f,\"max_ms\":%.4f,\"errors\":%lld,"
    "\"errors_by_code\":%s,\"mismatched\":%lld}\n";

void PrintCompensateAs(const char* format, const CompensateReport& r, const LoadOptions& o) {
  std::printf(format, r.streams, o.batch_samples, r.elapsed_s, static_cast<long long>(r.batches),
              static_cast<long long>(r.samples), r.samples_per_s, r.batch_latency.p50_s * 1e3,
              r.batch_latency.p99_s * 1e3, r.batch_latency.p999_s * 1e3,
              r.batch_latency.max_s * 1e3, static_cast<long long>(r.errors()),
              ErrorsJson(r.errors_by_code).c_str(), static_cast<long long>(r.mismatched_batches));
}

int PrintCompensate(const CompensateReport& r, const LoadOptions& o, bool json) {
  PrintCompensateAs(kCompensateText, r, o);
  for (const auto& [code, message] : r.first_error_message) {
    std::printf("  first %s: %s\n", code.c_str(), message.c_str());
  }
  if (json) PrintCompensateAs(kCompensateJson, r, o);
  return r.errors() == 0 && r.batches > 0 ? 0 : 1;
}

int PrintTrainStorm(const TrainStormReport& r, bool json) {
  std::printf(
      "train-storm: %d trainings in %.1f s: %d stored (%.2f/s), %d refused "
      "(RESOURCE_EXHAUSTED)\n"
      "call latency (stored): p50 %.1f ms, p99 %.1f ms, p99.9 %.1f ms, max %.1f ms\n"
      "errors: %lld %s\n",
      r.trainings, r.elapsed_s, r.stored, r.trainings_per_s, r.refused, r.call_latency.p50_s * 1e3,
      r.call_latency.p99_s * 1e3, r.call_latency.p999_s * 1e3, r.call_latency.max_s * 1e3,
      static_cast<long long>(r.errors()), ErrorsJson(r.errors_by_code).c_str());
  if (json) {
    std::printf(
        "{\"mode\":\"train-storm\",\"trainings\":%d,\"stored\":%d,\"refused\":%d,"
        "\"elapsed_s\":%.3f,\"trainings_per_s\":%.3f,\"p50_ms\":%.2f,\"p99_ms\":%.2f,"
        "\"p999_ms\":%.2f,\"max_ms\":%.2f,\"errors\":%lld,\"errors_by_code\":%s}\n",
        r.trainings, r.stored, r.refused, r.elapsed_s, r.trainings_per_s,
        r.call_latency.p50_s * 1e3, r.call_latency.p99_s * 1e3, r.call_latency.p999_s * 1e3,
        r.call_latency.max_s * 1e3, static_cast<long long>(r.errors()),
        ErrorsJson(r.errors_by_code).c_str());
  }
  return r.errors() == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  LoadOptions o;
  bool json = false;
  bool train_first = false;
  CLI::App app{"gyrocomp-loadgen: Compensate streams or a training storm against a local server"};
  app.require_subcommand(1);
  app.add_option("--target", o.target, "server host:port (loopback only)")->capture_default_str();
  app.add_option("--token", o.token, "bearer token")->envname("GYROCOMP_TOKEN");
  app.add_option("--tls-ca", o.tls_ca_path, "PEM CA bundle: speak TLS and trust this CA");
  app.add_option("--tls-cert", o.tls_cert_path, "PEM client certificate (mutual TLS)");
  app.add_option("--tls-key", o.tls_key_path, "PEM client private key (mutual TLS)");
  app.add_option("--tls-server-name", o.tls_server_name,
                 "name to check the server certificate against (default: the target host)");
  app.add_option("--serial", o.serial, "gyro serial to load")->capture_default_str();
  app.add_option("--channels", o.channels, "TCP connections to spread calls over")
      ->capture_default_str();
  app.add_option("--duration-s", o.duration_s, "seconds of load (at most 600)")
      ->capture_default_str();
  app.add_flag("--json", json, "also print one JSON line");
  CLI::App* compensate = app.add_subcommand("compensate", "concurrent Compensate streams");
  compensate->add_option("--streams", o.streams, "streams open at once")->capture_default_str();
  compensate->add_option("--batch", o.batch_samples, "samples per batch")->capture_default_str();
  compensate->add_option("--shadow", o.shadow_alias,
                         "alias every stream also runs as its shadow (e.g. candidate)");
  compensate->add_option("--max-batches", o.max_batches, "batches per stream (0: no limit)")
      ->capture_default_str();
  compensate->add_flag("--train-first", train_first,
                       "train a linear model for --serial first (so it has one)");
  CLI::App* storm = app.add_subcommand("train-storm", "many concurrent Train calls");
  storm->add_option("--trainings", o.trainings, "Train calls in all")->capture_default_str();
  storm->add_option("--concurrency", o.concurrency, "calls at a time")->capture_default_str();
  storm->add_option("--records", o.records, "simulated records per call")->capture_default_str();
  storm->add_option("--record-s", o.record_s, "seconds per record")->capture_default_str();
  storm->add_option("--recipe", o.recipe, "training recipe")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  if (const std::string problem = gyrocomp::loadgen::CheckOptions(o); !problem.empty()) {
    std::fprintf(stderr, "gyrocomp-loadgen: %s\n", problem.c_str());
    return 2;
  }
  if (const std::string problem = gyrocomp::loadgen::ReadTlsFiles(&o); !problem.empty()) {
    std::fprintf(stderr, "gyrocomp-loadgen: %s\n", problem.c_str());
    return 2;
  }
  if (storm->parsed()) return PrintTrainStorm(gyrocomp::loadgen::RunTrainStorm(o), json);
  if (train_first) {
    const grpc::Status trained = gyrocomp::loadgen::TrainOnce(o);
    if (!trained.ok()) {
      std::fprintf(stderr, "gyrocomp-loadgen: training %s failed: %s\n", o.serial.c_str(),
                   trained.error_message().c_str());
      return 1;
    }
  }
  return PrintCompensate(gyrocomp::loadgen::RunCompensateLoad(o), o, json);
}
