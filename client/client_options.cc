#include "client/client_options.h"

#include "absl/strings/str_cat.h"
#include "core/base/file_io.h"

namespace gyrocomp {
namespace {

absl::Status ReadPemFile(const std::string& path, std::string* out) {
  absl::StatusOr<std::string> text = ReadFile(path);
  if (!text.ok()) {
    const absl::Status& s = text.status();
    if (absl::IsNotFound(s) || absl::IsPermissionDenied(s)) return s;
    return absl::InvalidArgumentError(s.message());
  }
  *out = *std::move(text);
  if (out->find("-----BEGIN ") == std::string::npos) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' holds no PEM block"));
  }
  return absl::OkStatus();
}

absl::Status Invalid(const std::string& message) {
  return absl::InvalidArgumentError(absl::StrCat("client options: ", message));
}

}  // namespace

absl::Status LoadTlsFiles(const std::string& ca_path, const std::string& cert_path,
                          const std::string& key_path, ClientOptions* options) {
  if (cert_path.empty() != key_path.empty()) {
    return absl::InvalidArgumentError(
        "a client certificate needs its private key and vice versa (give both "
        "or neither)");
  }
  ClientOptions updated = *options;
  updated.use_tls = true;
  if (!ca_path.empty()) {
    absl::Status s = ReadPemFile(ca_path, &updated.tls_root_certs_pem);
    if (!s.ok()) return s;
  }
  if (!cert_path.empty()) {
    absl::Status s = ReadPemFile(cert_path, &updated.tls_client_cert_pem);
    if (!s.ok()) return s;
    s = ReadPemFile(key_path, &updated.tls_client_key_pem);
    if (!s.ok()) return s;
  }
  *options = std::move(updated);
  return absl::OkStatus();
}

absl::Status ValidateClientOptions(const ClientOptions& options) {
  if (options.addresses.empty()) return Invalid("no server address given");
  for (const std::string& address : options.addresses) {
    if (address.empty()) return Invalid("an address is empty");
  }
  if (options.call_deadline <= absl::ZeroDuration())
    return Invalid("call_deadline must be positive");
  if (options.evaluate_deadline <= absl::ZeroDuration()) {
    return Invalid("evaluate_deadline must be positive");
  }
  if (options.train_deadline <= absl::ZeroDuration())
    return Invalid("train_deadline must be positive");
  if (options.connect_timeout <= absl::ZeroDuration()) {
    return Invalid("connect_timeout must be positive");
  }
  const RetryPolicy& r = options.retry;
  if (r.max_attempts < 1) return Invalid("retry.max_attempts must be at least 1");
  if (r.initial_backoff < absl::ZeroDuration() || r.max_backoff < absl::ZeroDuration()) {
    return Invalid("retry backoff must not be negative");
  }
  if (!(r.multiplier >= 1.0)) return Invalid("retry.multiplier must be at least 1");
  if (!(r.jitter >= 0.0 && r.jitter < 1.0)) return Invalid("retry.jitter must be in [0, 1)");
  if (options.keepalive.time <= absl::ZeroDuration() ||
      options.keepalive.timeout <= absl::ZeroDuration()) {
    return Invalid("keepalive time and timeout must be positive");
  }
  if (options.batch_samples < 1) return Invalid("batch_samples must be at least 1");
  if (options.max_receive_message_bytes < 1) {
    return Invalid("max_receive_message_bytes must be positive");
  }
  if (options.tls_client_cert_pem.empty() != options.tls_client_key_pem.empty()) {
    return Invalid("tls_client_cert_pem and tls_client_key_pem go together");
  }
  if (!options.use_tls &&
      (!options.tls_root_certs_pem.empty() || !options.tls_client_cert_pem.empty() ||
       !options.tls_server_name.empty())) {
    return Invalid("TLS certificate fields are set but use_tls is false");
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
