#ifndef GYROCOMP_CLIENT_CALL_RUNNER_H_
#define GYROCOMP_CLIENT_CALL_RUNNER_H_

// Internal to gyrocomp_client: how every call is set up, retried or not.

#include <functional>
#include <memory>
#include <random>

#include "absl/status/status.h"
#include "absl/time/time.h"
#include "client/channel_set.h"
#include "client/client_options.h"
#include "grpcpp/client_context.h"

namespace gyrocomp {

// One attempt of a call on one endpoint; it makes its own context with
// CallRunner::NewContext. Returns the call's outcome (FromGrpcStatus of the
// gRPC status, or a client-side error). An attempt that may be repeated must
// reset its outputs first.
using CallAttempt = std::function<absl::Status(Endpoint&)>;

// Pause before attempt `failed_attempt` + 1 (RetryPolicy's formula), drawn
// with `rng` for the jitter.
absl::Duration RetryPause(const RetryPolicy& policy, int failed_attempt, std::mt19937_64& rng);

class CallRunner {
 public:
  CallRunner(ChannelSet* channels, const ClientOptions* options)
      : channels_(channels), options_(options) {}

  // A fresh context with the deadline (none for InfiniteFuture) and the
  // bearer token.
  std::unique_ptr<grpc::ClientContext> NewContext(absl::Time deadline) const;

  // Runs `attempt` until it returns anything but UNAVAILABLE, attempts run
  // out or `deadline` passes (RetryPolicy); each retry goes to the next
  // address. The last status is returned; when it is UNAVAILABLE its
  // message says which addresses were tried how often.
  absl::Status Idempotent(absl::Time deadline, const CallAttempt& attempt) const;

  // Waits up to connect_timeout (not past `deadline`) for a reachable
  // address, then runs `attempt` once there.
  absl::Status Once(absl::Time deadline, const CallAttempt& attempt) const;

  const ClientOptions& options() const { return *options_; }
  ChannelSet& channels() const { return *channels_; }

 private:
  ChannelSet* channels_;
  const ClientOptions* options_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_CALL_RUNNER_H_
