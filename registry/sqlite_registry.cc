// OpenSqliteRegistry (registry/sqlite_registry.h).

#include "registry/sqlite_registry.h"

#include <memory>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "registry/sqlite_connection.h"
#include "registry/sqlite_registry_impl.h"
#include "registry/sqlite_schema.h"

namespace gyrocomp {
namespace {

absl::Status ValidateOptions(const RegistryOptions& options) {
  if (options.busy_timeout_ms < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("busy_timeout_ms is ", options.busy_timeout_ms, "; must be >= 0"));
  }
  if (options.max_busy_retries < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_busy_retries is ", options.max_busy_retries, "; must be >= 0"));
  }
  if (options.max_idle_connections < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_idle_connections is ", options.max_idle_connections, "; must be >= 1"));
  }
  return absl::OkStatus();
}

}  // namespace

namespace registry_internal {

SqliteRegistry::SqliteRegistry(RegistryOptions options, std::unique_ptr<ConnectionPool> pool)
    : options_(std::move(options)), pool_(std::move(pool)) {}

}  // namespace registry_internal

absl::StatusOr<std::unique_ptr<ModelRegistry>> OpenSqliteRegistry(const std::string& path,
                                                                  const RegistryOptions& options) {
  using registry_internal::Connection;
  using registry_internal::ConnectionPool;
  if (absl::Status s = ValidateOptions(options); !s.ok()) return s;
  if (absl::Status s = registry_internal::PrepareRegistryFile(path, options); !s.ok()) {
    return s;
  }
  absl::StatusOr<std::unique_ptr<SQLite::Database>> db =
      registry_internal::OpenDatabase(path, options);
  if (!db.ok()) return db.status();
  if (absl::Status s = registry_internal::CheckAndMigrate(**db, path); !s.ok()) {
    return s;
  }
  absl::StatusOr<std::unique_ptr<Connection>> first = Connection::Create(*std::move(db));
  if (!first.ok()) return first.status();
  auto pool = std::make_unique<ConnectionPool>(path, options, *std::move(first));
  return std::make_unique<registry_internal::SqliteRegistry>(options, std::move(pool));
}

}  // namespace gyrocomp
