#ifndef GYROCOMP_REGISTRY_POSTGRES_REGISTRY_IMPL_H_
#define GYROCOMP_REGISTRY_POSTGRES_REGISTRY_IMPL_H_

// PostgresRegistry: the ModelRegistry over one PostgreSQL database.
// Internal to the registry library; callers use OpenPostgresRegistry().
//
// Concurrency: each call borrows its own connection from a pool. Reads are
// single statements or READ COMMITTED transactions; every write is one
// transaction that first locks the gyro's row, so the writes of one serial
// (from every replica) run one after another while other serials proceed
// in parallel. A call that fails transiently before COMMIT is retried on a
// fresh connection up to max_retries times.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "core/base/status_of.h"
#include "registry/model_registry.h"
#include "registry/postgres_change_feed.h"
#include "registry/postgres_connection.h"
#include "registry/postgres_pool.h"
#include "registry/postgres_registry.h"

namespace gyrocomp::registry_internal {

class PostgresRegistry final : public ModelRegistry {
 public:
  PostgresRegistry(std::string conninfo, PostgresRegistryOptions options,
                   std::unique_ptr<PgPool> pool);
  ~PostgresRegistry() override;

  absl::StatusOr<ModelVersionInfo> PutVersion(const NewModelVersion& version) override;
  absl::StatusOr<StoredModel> GetVersion(const std::string& serial, std::int64_t version,
                                         bool include_model) override;
  absl::StatusOr<std::int64_t> Resolve(const std::string& serial,
                                       const std::string& selector) override;
  absl::StatusOr<Page<GyroInfo>> ListGyros(const PageRequest& page) override;
  absl::StatusOr<Page<ModelVersionInfo>> ListModels(const std::string& serial,
                                                    const PageRequest& page) override;
  absl::StatusOr<AliasEvent> SetAlias(const std::string& serial, const std::string& alias,
                                      std::int64_t version,
                                      std::optional<std::int64_t> expected_version,
                                      const std::string& actor) override;
  absl::StatusOr<std::vector<AliasInfo>> ListAliases(const std::string& serial) override;
  absl::StatusOr<std::vector<AliasEvent>> AliasHistory(const std::string& serial,
                                                       const std::string& alias) override;
  absl::StatusOr<ScaleFactorEvent> SetScaleFactor(const std::string& serial,
                                                  std::optional<double> hz_per_deg_per_h,
                                                  const std::string& actor) override;
  absl::StatusOr<std::optional<double>> GetScaleFactor(const std::string& serial) override;
  absl::StatusOr<std::vector<ScaleFactorEvent>> ScaleFactorHistory(
      const std::string& serial) override;
  absl::StatusOr<std::int64_t> AppendAlarm(const StoredAlarm& alarm) override;
  absl::StatusOr<std::vector<StoredAlarm>> ListAlarms(const std::string& serial_prefix,
                                                      int limit) override;
  absl::Status AddShadowComparison(const ShadowComparison& delta) override;
  absl::StatusOr<std::vector<ShadowComparison>> ListShadowComparisons(
      const std::string& serial) override;
  absl::Status DeleteVersion(const std::string& serial, std::int64_t version) override;
  absl::Status CheckIntegrity() override;
  absl::StatusOr<RegistrySize> Size() override;
  absl::Status Watch(RegistryWatcher* watcher) override;

 private:
  // Runs fn(PgConnection&) on a pooled connection; transient failures are
  // retried on a fresh connection.
  template <typename Fn>
  auto Read(absl::string_view what, Fn&& fn) -> decltype(fn(std::declval<PgConnection&>()));
  // Same inside one transaction that commits only when fn returns OK. fn
  // appends the changes it notifies to *made (cleared before each attempt);
  // after the commit they go to this instance's watcher at once, so this
  // replica reads its own writes without waiting for the notification.
  template <typename Fn>
  auto Write(absl::string_view what, std::vector<RegistryChange>* made, Fn&& fn)
      -> decltype(fn(std::declval<PgConnection&>()));

  const std::string conninfo_;
  const PostgresRegistryOptions options_;
  const std::unique_ptr<PgPool> pool_;
  std::mutex feed_mu_;
  std::unique_ptr<PgChangeFeed> feed_;  // guarded by feed_mu_
  std::atomic<RegistryWatcher*> watcher_{nullptr};
};

// Helpers shared by the reads and writes (postgres_registry_reads.cc).

// OK when the gyro exists; NOT_FOUND naming the serial otherwise.
absl::Status PgGyroExists(PgConnection& c, const std::string& serial, absl::string_view what);
// OK when (serial, version) exists; NOT_FOUND naming the serial (unknown
// gyro) or the version otherwise.
absl::Status PgVersionExists(PgConnection& c, const std::string& serial, std::int64_t version,
                             absl::string_view what);

// Inside a write transaction: locks the gyro's row. NOT_FOUND when the
// gyro does not exist (postgres_registry_writes.cc).
absl::Status LockGyro(PgConnection& c, const std::string& serial, absl::string_view what);
// Inside a write transaction that holds the gyro's row lock: sets its scale
// factor to `to` and appends a history row, returning it; with
// only_if_changed an unchanged value writes nothing and returns nullopt
// (postgres_scale_factor.cc).
absl::StatusOr<std::optional<ScaleFactorEvent>> PgChangeScaleFactor(
    PgConnection& c, const std::string& serial, std::optional<double> to, const std::string& actor,
    std::int64_t now_us, bool only_if_changed, absl::string_view what);

template <typename Fn>
auto PostgresRegistry::Read(absl::string_view what, Fn&& fn)
    -> decltype(fn(std::declval<PgConnection&>())) {
  for (int attempt = 0;; ++attempt) {
    auto result = [&]() -> decltype(fn(std::declval<PgConnection&>())) {
      absl::StatusOr<PgPool::Lease> lease = pool_->Acquire();
      if (!lease.ok()) {
        return absl::Status(lease.status().code(),
                            absl::StrCat(what, ": ", lease.status().message()));
      }
      return fn(**lease);
    }();
    if (result.ok() || !absl::IsUnavailable(StatusOf(result)) || attempt >= options_.max_retries) {
      return result;
    }
    // A lost connection usually means the server restarted: the other idle
    // connections are dead too.
    pool_->DropIdle();
  }
}

template <typename Fn>
auto PostgresRegistry::Write(absl::string_view what, std::vector<RegistryChange>* made, Fn&& fn)
    -> decltype(fn(std::declval<PgConnection&>())) {
  using Result = decltype(fn(std::declval<PgConnection&>()));
  Result result = Read(what, [&](PgConnection& c) -> Result {
    made->clear();
    absl::StatusOr<PgTransaction> tx = PgTransaction::Begin(c, what);
    if (!tx.ok()) return tx.status();
    Result written = fn(c);
    if (!written.ok()) return written;  // rolled back by ~PgTransaction
    if (absl::Status s = tx->Commit(what); !s.ok()) return s;
    return written;
  });
  if (RegistryWatcher* watcher = watcher_.load(); result.ok() && watcher != nullptr) {
    for (const RegistryChange& change : *made) watcher->OnChange(change);
  }
  return result;
}

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_POSTGRES_REGISTRY_IMPL_H_
