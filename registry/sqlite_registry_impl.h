#ifndef GYROCOMP_REGISTRY_SQLITE_REGISTRY_IMPL_H_
#define GYROCOMP_REGISTRY_SQLITE_REGISTRY_IMPL_H_

// SqliteRegistry: the ModelRegistry over one SQLite file. Internal to the
// registry library; callers use OpenSqliteRegistry().
//
// Concurrency: each call borrows its own connection from a pool, so reads
// run concurrently with each other and (thanks to WAL) with a write. Writes
// of this instance are serialized by write_mu_ so its threads queue fairly
// instead of spinning on SQLite's busy handler; writes of other instances
// and processes are serialized by SQLite's write lock, taken up front with
// BEGIN IMMEDIATE and waited for up to busy_timeout_ms. A call that still
// finds the store busy is retried max_busy_retries times, then UNAVAILABLE.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "SQLiteCpp/Transaction.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/base/status_of.h"
#include "registry/model_registry.h"
#include "registry/request_checks.h"
#include "registry/sqlite_connection.h"
#include "registry/sqlite_error.h"
#include "registry/sqlite_registry.h"

namespace gyrocomp::registry_internal {

class SqliteRegistry final : public ModelRegistry {
 public:
  SqliteRegistry(RegistryOptions options, std::unique_ptr<ConnectionPool> pool);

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

 private:
  // Runs fn(Connection&) on a pooled connection; exceptions become statuses
  // and busy outcomes are retried.
  template <typename Fn>
  auto Read(absl::string_view what, Fn&& fn) -> decltype(fn(std::declval<Connection&>()));
  // Same inside one BEGIN IMMEDIATE transaction that commits only when fn
  // returns OK (RAII rollback otherwise).
  template <typename Fn>
  auto Write(absl::string_view what, Fn&& fn) -> decltype(fn(std::declval<Connection&>()));

  const RegistryOptions options_;
  const std::unique_ptr<ConnectionPool> pool_;
  // Serializes this instance's write transactions.
  std::mutex write_mu_;
};

// Helpers shared by the reads and writes (sqlite_registry_reads.cc).

// NOT_FOUND naming the serial when the gyro does not exist, else naming the
// version of that gyro.
absl::Status VersionNotFound(Connection& c, const std::string& serial, std::int64_t version);
// OK when the gyro exists; NOT_FOUND naming the serial otherwise.
absl::Status GyroExists(Connection& c, const std::string& serial);
// True when (serial, version) exists.
bool VersionExists(Connection& c, const std::string& serial, std::int64_t version);

// Inside a write transaction: sets the gyro's scale factor to `to` and
// appends a history row, returning it; with only_if_changed, an unchanged
// value writes nothing and returns nullopt. NOT_FOUND for an unknown gyro
// (sqlite_scale_factor.cc).
absl::StatusOr<std::optional<ScaleFactorEvent>> ChangeScaleFactor(
    Connection& c, const std::string& serial, std::optional<double> to, const std::string& actor,
    std::int64_t now_us, bool only_if_changed);

template <typename Fn>
auto SqliteRegistry::Read(absl::string_view what, Fn&& fn)
    -> decltype(fn(std::declval<Connection&>())) {
  for (int attempt = 0;; ++attempt) {
    auto result = [&]() -> decltype(fn(std::declval<Connection&>())) {
      absl::StatusOr<ConnectionPool::Lease> lease = pool_->Acquire();
      if (!lease.ok()) return lease.status();
      return GuardSqlite(what, [&] { return fn(**lease); });
    }();
    if (result.ok() || !IsRetryable(StatusOf(result)) || attempt >= options_.max_busy_retries) {
      return result;
    }
  }
}

template <typename Fn>
auto SqliteRegistry::Write(absl::string_view what, Fn&& fn)
    -> decltype(fn(std::declval<Connection&>())) {
  using Result = decltype(fn(std::declval<Connection&>()));
  std::lock_guard<std::mutex> lock(write_mu_);
  return Read(what, [&](Connection& c) -> Result {
    SQLite::Transaction tx(c.db(), SQLite::TransactionBehavior::IMMEDIATE);
    Result result = fn(c);
    if (result.ok()) tx.commit();
    return result;
  });
}

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_SQLITE_REGISTRY_IMPL_H_
