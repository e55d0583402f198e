#include "bench/loadgen/load_options.h"

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/base/file_io.h"

namespace gyrocomp::loadgen {
namespace {

constexpr int kMaxStreams = 1024;
constexpr double kMaxDurationS = 600.0;
constexpr int kMaxTrainings = 10000;

bool IsLoopbackTarget(const std::string& target) {
  std::string host = target;
  if (absl::StartsWith(host, "ipv4:")) host = host.substr(5);
  if (absl::StartsWith(host, "[::1]:") || absl::StartsWith(host, "ipv6:[::1]:")) return true;
  const std::size_t colon = host.rfind(':');
  if (colon != std::string::npos) host = host.substr(0, colon);
  return host == "localhost" || absl::StartsWith(host, "127.");
}

std::string ReadPem(const std::string& path, const char* what, std::string* pem) {
  absl::StatusOr<std::string> text = ReadFile(path);
  if (!text.ok()) return absl::StrCat("cannot read ", what, " ", path);
  *pem = *std::move(text);
  return "";
}

std::shared_ptr<grpc::ChannelCredentials> Credentials(const LoadOptions& options) {
  if (options.tls_ca_pem.empty()) return grpc::InsecureChannelCredentials();
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = options.tls_ca_pem;
  ssl.pem_cert_chain = options.tls_cert_pem;
  ssl.pem_private_key = options.tls_key_pem;
  return grpc::SslCredentials(ssl);
}

}  // namespace

std::string ReadTlsFiles(LoadOptions* o) {
  if (o->tls_cert_path.empty() != o->tls_key_path.empty()) {
    return "--tls-cert and --tls-key go together";
  }
  if (o->tls_ca_path.empty()) {
    if (!o->tls_cert_path.empty() || !o->tls_server_name.empty()) {
      return "--tls-cert, --tls-key and --tls-server-name need --tls-ca";
    }
    return "";
  }
  if (std::string p = ReadPem(o->tls_ca_path, "TLS CA", &o->tls_ca_pem); !p.empty()) return p;
  if (o->tls_cert_path.empty()) return "";
  if (std::string p = ReadPem(o->tls_cert_path, "TLS certificate", &o->tls_cert_pem); !p.empty()) {
    return p;
  }
  return ReadPem(o->tls_key_path, "TLS key", &o->tls_key_pem);
}

std::string CheckOptions(const LoadOptions& o) {
  if (!IsLoopbackTarget(o.target)) {
    return absl::StrCat("target ", o.target,
                        " is not a loopback address; the load generator only loads this machine");
  }
  if (o.streams < 1 || o.streams > kMaxStreams) {
    return absl::StrCat("streams must be 1..", kMaxStreams);
  }
  if (o.batch_samples < 1) return "batch must be at least 1";
  if (!(o.duration_s > 0) || o.duration_s > kMaxDurationS) {
    return absl::StrCat("duration-s must be in (0, ", kMaxDurationS, "]");
  }
  if (o.max_batches < 0) return "max-batches must not be negative";
  if (o.channels < 1) return "channels must be at least 1";
  if (o.trainings < 1 || o.trainings > kMaxTrainings) {
    return absl::StrCat("trainings must be 1..", kMaxTrainings);
  }
  if (o.concurrency < 1 || o.concurrency > kMaxStreams) {
    return absl::StrCat("concurrency must be 1..", kMaxStreams);
  }
  if (o.records < 1 || !(o.record_s > 0)) return "records and record-s must be positive";
  return "";
}

std::vector<std::shared_ptr<grpc::Channel>> MakeChannels(const LoadOptions& options) {
  std::vector<std::shared_ptr<grpc::Channel>> channels;
  const std::shared_ptr<grpc::ChannelCredentials> credentials = Credentials(options);
  for (int i = 0; i < options.channels; ++i) {
    grpc::ChannelArguments args;
    // Distinct arguments keep gRPC from sharing one connection.
    args.SetInt("gyrocomp.loadgen.channel", i);
    args.SetMaxReceiveMessageSize(64 * 1024 * 1024);
    args.SetMaxSendMessageSize(64 * 1024 * 1024);
    if (!options.tls_server_name.empty()) args.SetSslTargetNameOverride(options.tls_server_name);
    channels.push_back(grpc::CreateCustomChannel(options.target, credentials, args));
  }
  return channels;
}

void Authorize(const LoadOptions& options, grpc::ClientContext& context) {
  if (!options.token.empty()) context.AddMetadata("authorization", "Bearer " + options.token);
}

}  // namespace gyrocomp::loadgen
