#include "server/engine/client_stream_quota.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace gyrocomp {

ClientStreamQuota::Slot::Slot(Slot&& other) noexcept
    : quota_(std::exchange(other.quota_, nullptr)), client_(std::move(other.client_)) {}

ClientStreamQuota::Slot& ClientStreamQuota::Slot::operator=(Slot&& other) noexcept {
  if (this != &other) {
    Release();
    quota_ = std::exchange(other.quota_, nullptr);
    client_ = std::move(other.client_);
  }
  return *this;
}

void ClientStreamQuota::Slot::Release() {
  if (quota_ == nullptr) return;
  std::exchange(quota_, nullptr)->Release(client_);
}

absl::StatusOr<ClientStreamQuota::Slot> ClientStreamQuota::Acquire(const std::string& client) {
  std::lock_guard<std::mutex> lock(mu_);
  std::int64_t& open = open_[client];
  if (open >= max_streams_per_client_) {
    return absl::ResourceExhaustedError(
        absl::StrCat("client ", client, " already has ", open,
                     " streams open, the most one client may have (max-streams-per-client = ",
                     max_streams_per_client_, "); end one first"));
  }
  ++open;
  return Slot(this, client);
}

std::int64_t ClientStreamQuota::open(const std::string& client) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = open_.find(client);
  return it == open_.end() ? 0 : it->second;
}

void ClientStreamQuota::Release(const std::string& client) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = open_.find(client);
  if (it == open_.end()) return;
  if (--it->second <= 0) open_.erase(it);
}

}  // namespace gyrocomp
