#include "registry/postgres_pool.h"

#include <utility>

namespace gyrocomp::registry_internal {

PgPool::Lease::~Lease() {
  if (pool_ != nullptr && connection_ != nullptr) {
    pool_->Release(std::move(connection_));
  }
}

PgPool::PgPool(std::string conninfo, std::vector<PgStatement> statements, int max_idle)
    : conninfo_(std::move(conninfo)),
      statements_(std::move(statements)),
      max_idle_(static_cast<std::size_t>(max_idle)) {}

absl::StatusOr<PgPool::Lease> PgPool::Acquire() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!idle_.empty()) {
      std::unique_ptr<PgConnection> connection = std::move(idle_.back());
      idle_.pop_back();
      return Lease(this, std::move(connection));
    }
  }
  absl::StatusOr<std::unique_ptr<PgConnection>> fresh =
      PgConnection::Connect(conninfo_, statements_);
  if (!fresh.ok()) return fresh.status();
  return Lease(this, *std::move(fresh));
}

void PgPool::DropIdle() {
  std::vector<std::unique_ptr<PgConnection>> dropped;
  std::lock_guard<std::mutex> lock(mu_);
  dropped.swap(idle_);
}

void PgPool::Release(std::unique_ptr<PgConnection> connection) {
  if (!connection->IsReusable()) return;  // closed here
  std::lock_guard<std::mutex> lock(mu_);
  if (idle_.size() < max_idle_) idle_.push_back(std::move(connection));
}

}  // namespace gyrocomp::registry_internal
