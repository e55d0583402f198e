// OpenPostgresRegistry (registry/postgres_registry.h) and the parts of
// PostgresRegistry that are neither reads nor writes.

#include "registry/postgres_registry.h"

#include <memory>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "registry/postgres_registry_impl.h"
#include "registry/postgres_schema.h"
#include "registry/postgres_statements.h"

namespace gyrocomp {
namespace {

absl::Status ValidateOptions(const PostgresRegistryOptions& o) {
  if (o.connect_timeout_s < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("connect_timeout_s is ", o.connect_timeout_s, "; must be >= 1"));
  }
  if (o.statement_timeout_ms < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("statement_timeout_ms is ", o.statement_timeout_ms, "; must be >= 1"));
  }
  if (o.max_retries < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_retries is ", o.max_retries, "; must be >= 0"));
  }
  if (o.max_idle_connections < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_idle_connections is ", o.max_idle_connections, "; must be >= 1"));
  }
  return absl::OkStatus();
}

// The caller's conninfo with the registry's session settings added:
// statement, lock and idle-transaction timeouts, the application name, and
// connect_timeout unless the caller set one.
std::string WithSessionSettings(const std::string& conninfo, const PostgresRegistryOptions& o) {
  const std::string options = absl::StrCat(
      "-c statement_timeout=", o.statement_timeout_ms, " -c lock_timeout=", o.statement_timeout_ms,
      " -c idle_in_transaction_session_timeout=", 6 * o.statement_timeout_ms);
  const bool has_timeout = absl::StrContains(conninfo, "connect_timeout");
  if (IsPostgresLocation(conninfo)) {
    std::string escaped;
    for (char ch : options) {
      if (ch == ' ') {
        escaped += "%20";
      } else if (ch == '=') {
        escaped += "%3D";
      } else {
        escaped += ch;
      }
    }
    std::string uri = conninfo;
    uri += absl::StrContains(conninfo, "?") ? "&" : "?";
    if (!has_timeout) {
      absl::StrAppend(&uri, "connect_timeout=", o.connect_timeout_s, "&");
    }
    absl::StrAppend(&uri, "application_name=gyrocomp&options=", escaped);
    return uri;
  }
  std::string kv = conninfo;
  if (!has_timeout) absl::StrAppend(&kv, " connect_timeout=", o.connect_timeout_s);
  absl::StrAppend(&kv, " application_name=gyrocomp options='", options, "'");
  return kv;
}

}  // namespace

bool IsPostgresLocation(const std::string& location) {
  return absl::StartsWith(location, "postgresql://") || absl::StartsWith(location, "postgres://");
}

namespace registry_internal {

PostgresRegistry::PostgresRegistry(std::string conninfo, PostgresRegistryOptions options,
                                   std::unique_ptr<PgPool> pool)
    : conninfo_(std::move(conninfo)), options_(std::move(options)), pool_(std::move(pool)) {}

PostgresRegistry::~PostgresRegistry() {
  std::lock_guard<std::mutex> lock(feed_mu_);
  feed_.reset();  // joins the listener before the pool goes
}

absl::Status PostgresRegistry::Watch(RegistryWatcher* watcher) {
  std::lock_guard<std::mutex> lock(feed_mu_);
  if (feed_ != nullptr) {
    return absl::FailedPreconditionError("this registry already has a watcher");
  }
  watcher_ = watcher;
  feed_ = std::make_unique<PgChangeFeed>(conninfo_, watcher);
  return absl::OkStatus();
}

}  // namespace registry_internal

absl::StatusOr<std::unique_ptr<ModelRegistry>> OpenPostgresRegistry(
    const std::string& conninfo, const PostgresRegistryOptions& options) {
  using registry_internal::PgConnection;
  if (absl::Status s = ValidateOptions(options); !s.ok()) return s;
  if (conninfo.empty()) {
    return absl::InvalidArgumentError("registry connection string is empty");
  }
  const std::string full = WithSessionSettings(conninfo, options);
  absl::StatusOr<std::unique_ptr<PgConnection>> first = PgConnection::Connect(full, {});
  if (!first.ok()) return first.status();
  if (absl::Status s = registry_internal::CheckAndMigratePostgres(**first); !s.ok()) {
    return s;
  }
  auto pool = std::make_unique<registry_internal::PgPool>(
      full, registry_internal::pg::RegistryStatements(), options.max_idle_connections);
  return std::make_unique<registry_internal::PostgresRegistry>(full, options, std::move(pool));
}

}  // namespace gyrocomp
