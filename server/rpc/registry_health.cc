#include "server/rpc/registry_health.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "absl/strings/str_cat.h"
#include "registry/postgres_registry.h"
#include "registry/registry_factory.h"
#include "server/rpc/event_log.h"
#include "spdlog/spdlog.h"

namespace gyrocomp {

RegistryHealth::RegistryHealth(std::function<absl::Status()> probe,
                               std::vector<std::string> services,
                               std::chrono::milliseconds interval)
    : probe_(std::move(probe)), services_(std::move(services)), interval_(interval) {}

RegistryHealth::~RegistryHealth() { Drain(); }

void RegistryHealth::Start(grpc::HealthCheckServiceInterface* health) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    health_ = health;
  }
  ProbeAndSet();
  thread_ = std::thread([this] { Run(); });
}

void RegistryHealth::ProbeSoon() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    probe_now_ = true;
  }
  wake_.notify_one();
}

void RegistryHealth::Drain() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!drained_) {
      drained_ = true;
      if (known_) SetLocked(false, absl::CancelledError("draining: the server is shutting down"));
    }
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

bool RegistryHealth::registry_up() const {
  std::lock_guard<std::mutex> lock(mu_);
  return up_ && !drained_;
}

void RegistryHealth::Run() {
  std::unique_lock<std::mutex> lock(mu_);
  while (!drained_) {
    wake_.wait_for(lock, interval_, [this] { return drained_ || probe_now_; });
    if (drained_) return;
    probe_now_ = false;
    lock.unlock();
    ProbeAndSet();
    lock.lock();
  }
}

void RegistryHealth::ProbeAndSet() {
  // The probe runs unlocked: a registry that hangs must not block
  // ProbeSoon() or registry_up().
  const absl::Status status = probe_();
  std::lock_guard<std::mutex> lock(mu_);
  if (drained_) return;
  SetLocked(status.ok(), status);
}

void RegistryHealth::SetLocked(bool serving, const absl::Status& why) {
  const bool changed = !known_ || serving != up_;
  up_ = serving;
  known_ = true;
  if (!changed) return;
  if (health_ != nullptr) {
    health_->SetServingStatus(serving);
    for (const std::string& service : services_) health_->SetServingStatus(service, serving);
  }
  LogEvent event("health.changed");
  event.With("status", serving ? "SERVING" : "NOT_SERVING");
  if (!why.ok()) event.With("reason", std::string(why.message()));
  if (serving || absl::IsCancelled(why)) {
    spdlog::info("{}", event.line());
  } else {
    spdlog::error("{}", event.line());
  }
}

absl::Status ProbeRegistry(ModelRegistry& registry, const std::string& location) {
  const absl::StatusOr<RegistrySize> size = registry.Size();
  if (!size.ok()) {
    return absl::UnavailableError(absl::StrCat("registry ", RedactRegistryLocation(location),
                                               " does not answer: ", size.status().message()));
  }
  if (IsPostgresLocation(location)) return absl::OkStatus();
  std::filesystem::path file(location);
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  for (const std::filesystem::path& path : {file, dir}) {
    if (::access(path.c_str(), W_OK) != 0) {
      return absl::UnavailableError(absl::StrCat("registry ", location, ": ", path.string(),
                                                 " is not writable: ", std::strerror(errno)));
    }
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
