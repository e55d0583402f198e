#ifndef GYROCOMP_CLIENT_CLIENT_OPTIONS_H_
#define GYROCOMP_CLIENT_CLIENT_OPTIONS_H_

#include <functional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/time/time.h"

namespace gyrocomp {

// How idempotent calls (ListGyros, ListModels, GetModel, ListAliases,
// AliasHistory, ExportModel, Evaluate and the whole-record Compensate) retry
// when the server is UNAVAILABLE (not started yet, restarting, network
// down). Attempt k (k = 1, 2, ...) that fails with UNAVAILABLE is followed,
// after a pause of
//   min(max_backoff, initial_backoff * multiplier^(k-1)) * (1 ± jitter)
// (cut short when the next address becomes reachable meanwhile), by
// attempt k + 1 on the next server address, until max_attempts attempts
// were made or the call's deadline has passed. Any other code is returned at
// once. Calls that change the registry (SetAlias, DeleteModel, ImportModel)
// and Train are never repeated; they only wait up to connect_timeout for a
// server to become reachable before their single attempt.
struct RetryPolicy {
  int max_attempts = 6;  // 1 disables retries
  absl::Duration initial_backoff = absl::Milliseconds(250);
  absl::Duration max_backoff = absl::Seconds(5);
  double multiplier = 2.0;
  double jitter = 0.2;  // fraction, [0, 1)
  // Called before each pause with the attempt that failed (1-based), its
  // status and the pause; e.g. to print "server unavailable, retrying".
  // May be empty. Called on the calling thread.
  std::function<void(int attempt, const absl::Status& status, absl::Duration pause)> on_retry;
};

// HTTP/2 keepalive of the channel, for hours-long bench streams that may sit
// idle between records. While a call is open the client pings every `time`
// and drops the connection when a ping stays unanswered for `timeout`, so a
// dead peer (cable pulled, host powered off) is noticed within time +
// timeout instead of the kernel's TCP timeout, and NAT/firewall state is
// kept alive. Pings go on while the call sends no data (a training the
// client waits for, a quiet bench).
//
// A server refuses pings more frequent than its policy allows on a call
// without data: gRPC's default is one per 5 minutes, and after a few
// early pings it closes the connection ("too_many_pings" / keepalive
// watchdog), which would end an idle stream. The default here, 5.5 min,
// stays inside that policy; against a server that allows pings every 10 s
// (GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS) 30 s notices a
// dead peer much sooner.
struct KeepaliveOptions {
  absl::Duration time = absl::Seconds(330);    // GRPC_ARG_KEEPALIVE_TIME_MS
  absl::Duration timeout = absl::Seconds(10);  // GRPC_ARG_KEEPALIVE_TIMEOUT_MS
  // Ping also while no call is open (GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS).
  bool permit_without_calls = false;
};

// Where the server is and how to talk to it. Every field has a working
// default except `addresses`.
struct ClientOptions {
  // gRPC targets of one or more equivalent servers, tried in order:
  // "host:port", "127.0.0.1:50051", "[::1]:50051", "dns:///gyro.lab:50051"
  // (a DNS name with several A/AAAA records is spread over by gRPC itself),
  // "ipv4:10.0.0.1:50051,10.0.0.2:50051", "unix:/run/gyrocomp.sock".
  // A call that finds one address unreachable moves on to the next; the
  // client then keeps using the address that answered.
  // REQUIRES: at least one non-empty entry.
  std::vector<std::string> addresses;
  // Spread calls over the servers with gRPC's own round_robin load
  // balancing instead of sticking to one: each channel round-robins over
  // the addresses its target resolves to (every A/AAAA record of a DNS
  // name), and several literal IPv4 "a.b.c.d:port" addresses become one
  // channel "ipv4:a:p,b:p,..." balanced the same way. A server that goes
  // away is skipped by new calls; calls already on it fail UNAVAILABLE.
  bool round_robin = false;

  // Bearer token sent as "authorization: Bearer <token>" on every call;
  // empty sends none. Servers started without tokens ignore it.
  std::string token;

  // TLS. With use_tls false the channel is plaintext (loopback, lab
  // networks); then the certificate fields must be empty.
  bool use_tls = false;
  // PEM root certificates that sign the server's certificate; empty uses
  // the system's roots.
  std::string tls_root_certs_pem;
  // Client certificate chain and private key (PEM) for mutual TLS; both or
  // neither.
  std::string tls_client_cert_pem;
  std::string tls_client_key_pem;
  // Host name to check the server certificate against instead of the one in
  // the address (e.g. connecting by IP to a certificate issued for a name).
  std::string tls_server_name;

  // Deadline of each unary registry call, retries included.
  absl::Duration call_deadline = absl::Seconds(30);
  // Deadline of a whole Evaluate or whole-record Compensate call.
  absl::Duration evaluate_deadline = absl::Minutes(30);
  // Deadline of a Train call (upload plus training); InfiniteDuration()
  // means none (cancel through the progress callback instead).
  absl::Duration train_deadline = absl::InfiniteDuration();
  // How long a call that is not retried (Train, an open Compensate stream,
  // SetAlias, ...) waits for some address to become reachable before it
  // fails with UNAVAILABLE.
  absl::Duration connect_timeout = absl::Seconds(20);

  RetryPolicy retry;
  KeepaliveOptions keepalive;

  // Samples per SampleBatch message when the client splits records. 8192
  // samples of three channels are about 200 kB per message.
  int batch_samples = 8192;
  // Largest response accepted, bytes (an exported model is far smaller).
  int max_receive_message_bytes = 64 << 20;
};

// Reads PEM files into `options` and sets use_tls: `ca_path` into
// tls_root_certs_pem, `cert_path`/`key_path` into the client certificate
// fields. Empty paths are skipped (an all-empty call still turns TLS on, with
// the system roots). NOT_FOUND / PERMISSION_DENIED naming the file when it
// cannot be read; INVALID_ARGUMENT when only one of cert_path and key_path
// is given or a file holds no PEM block.
absl::Status LoadTlsFiles(const std::string& ca_path, const std::string& cert_path,
                          const std::string& key_path, ClientOptions* options);

// INVALID_ARGUMENT naming the field for options Client::Create rejects: no
// address, an empty address, a non-positive deadline or batch size,
// max_attempts < 1, negative backoff, multiplier < 1, jitter outside [0, 1),
// keepalive time or timeout not positive, only one of client certificate and
// key, or certificate fields without use_tls.
absl::Status ValidateClientOptions(const ClientOptions& options);

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_CLIENT_OPTIONS_H_
