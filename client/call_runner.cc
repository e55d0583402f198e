#include "client/call_runner.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

absl::Duration RetryPause(const RetryPolicy& policy, int failed_attempt, std::mt19937_64& rng) {
  const double growth = std::pow(policy.multiplier, std::max(0, failed_attempt - 1));
  absl::Duration pause = policy.initial_backoff * growth;
  if (pause > policy.max_backoff) pause = policy.max_backoff;
  if (policy.jitter > 0.0) {
    std::uniform_real_distribution<double> u(1.0 - policy.jitter, 1.0 + policy.jitter);
    pause = pause * u(rng);
  }
  return pause;
}

std::unique_ptr<grpc::ClientContext> CallRunner::NewContext(absl::Time deadline) const {
  auto context = std::make_unique<grpc::ClientContext>();
  if (deadline != absl::InfiniteFuture()) context->set_deadline(absl::ToChronoTime(deadline));
  if (!options_->token.empty()) {
    context->AddMetadata("authorization", absl::StrCat("Bearer ", options_->token));
  }
  return context;
}

absl::Status CallRunner::Idempotent(absl::Time deadline, const CallAttempt& attempt) const {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  const RetryPolicy& policy = options_->retry;
  absl::Status status;
  int attempts = 0;
  while (true) {
    Endpoint& endpoint = channels_->FromPreferred(0);
    status = attempt(endpoint);
    ++attempts;
    if (status.code() != absl::StatusCode::kUnavailable) {
      if (status.ok()) channels_->Prefer(endpoint);
      return status;
    }
    // Move on: the next attempt starts at the following address.
    if (channels_->size() > 1) channels_->Prefer(channels_->FromPreferred(1));
    if (attempts >= policy.max_attempts) break;
    const absl::Duration pause = RetryPause(policy, attempts, rng);
    if (absl::Now() + pause >= deadline) break;
    if (policy.on_retry) policy.on_retry(attempts, status, pause);
    channels_->PauseWatchingPreferred(pause);
  }
  return absl::UnavailableError(
      absl::StrCat("gyrocomp-server unavailable at ", channels_->Describe(), " (", attempts,
                   attempts == 1 ? " attempt" : " attempts", "): ", status.message()));
}

absl::Status CallRunner::Once(absl::Time deadline, const CallAttempt& attempt) const {
  const absl::Time call_start = absl::Now();
  const absl::Time connect_by = std::min(deadline, call_start + options_->connect_timeout);
  absl::StatusOr<Endpoint*> endpoint = channels_->WaitForReady(connect_by);
  if (!endpoint.ok()) {
    return absl::UnavailableError(absl::StrCat(
        endpoint.status().message(), " within ",
        absl::FormatDuration(std::min(options_->connect_timeout, connect_by - call_start))));
  }
  return attempt(**endpoint);
}

}  // namespace gyrocomp
