#ifndef GYROCOMP_BENCH_LOADGEN_LOAD_OPTIONS_H_
#define GYROCOMP_BENCH_LOADGEN_LOAD_OPTIONS_H_

#include <grpcpp/grpcpp.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gyrocomp::loadgen {

// What one loadgen run does. Every loop is bounded: by duration_s, by
// max_batches per stream, and by the caps checked in CheckOptions.
struct LoadOptions {
  // host:port of the server; must be a loopback address.
  std::string target = "127.0.0.1:50051";
  std::string token;  // bearer token; empty: none
  // TLS: with a CA file the channels are TLS and trust that CA; a client
  // certificate and key (both or neither) are presented for mutual TLS;
  // server_name overrides the name checked against the server's
  // certificate (default: the target's host). Empty: plaintext.
  std::string tls_ca_path;
  std::string tls_cert_path;
  std::string tls_key_path;
  std::string tls_server_name;
  // The PEM contents of those files, filled by ReadTlsFiles.
  std::string tls_ca_pem;
  std::string tls_cert_pem;
  std::string tls_key_pem;
  std::string serial = "LOAD-0001";
  // Compensate mode: the alias every stream also runs as its shadow
  // (StreamHeader.shadow; empty: none).
  std::string shadow_alias;
  // Compensate mode: streams open at once, samples per batch, seconds.
  int streams = 8;
  int batch_samples = 100;
  double duration_s = 10.0;
  std::int64_t max_batches = 0;  // per stream; 0: until duration_s
  // gRPC channels (TCP connections) the streams are spread over.
  int channels = 4;
  // Train mode: trainings in all, at most `concurrency` at a time, each
  // with `records` simulated records of `record_s` seconds; recipe.
  int trainings = 20;
  int concurrency = 8;
  int records = 2;
  double record_s = 600.0;
  std::string recipe = "linear";
};

// INVALID_ARGUMENT-style message, or empty when the options are usable:
// positive counts, streams <= 1024, duration <= 600 s, a loopback target.
std::string CheckOptions(const LoadOptions& options);

// Reads the TLS files named in `options` into its *_pem fields. A message
// naming the file or the missing half of a certificate/key pair, or empty
// when they are read (or there are none).
std::string ReadTlsFiles(LoadOptions* options);

// `options.channels` channels to the target: plaintext, or TLS trusting
// tls_ca_pem (presenting tls_cert_pem when set) once ReadTlsFiles has run.
std::vector<std::shared_ptr<grpc::Channel>> MakeChannels(const LoadOptions& options);

// Adds the bearer token, when there is one.
void Authorize(const LoadOptions& options, grpc::ClientContext& context);

}  // namespace gyrocomp::loadgen

#endif  // GYROCOMP_BENCH_LOADGEN_LOAD_OPTIONS_H_
