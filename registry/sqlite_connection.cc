#include "registry/sqlite_connection.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/strings/str_cat.h"
#include "registry/sqlite_error.h"

namespace gyrocomp::registry_internal {

absl::Status PrepareRegistryFile(const std::string& path, const RegistryOptions& options) {
  namespace fs = std::filesystem;
  if (path.empty()) {
    return absl::InvalidArgumentError("registry path is empty");
  }
  const fs::path file(path);
  std::error_code ec;
  if (fs::exists(file, ec)) return absl::OkStatus();
  if (!options.create_if_missing) {
    return absl::NotFoundError(absl::StrCat("registry file ", path, " does not exist"));
  }
  if (file.has_parent_path() && !fs::exists(file.parent_path(), ec)) {
    fs::create_directories(file.parent_path(), ec);
    if (ec) {
      return absl::UnavailableError(absl::StrCat("cannot create directory ",
                                                 file.parent_path().string(), ": ", ec.message()));
    }
    // The directory that holds the registry is the owner's alone (0700),
    // whatever the umask; directories above it keep the umask's mode.
    fs::permissions(file.parent_path(), fs::perms::owner_all, ec);
    if (ec) {
      return absl::UnavailableError(absl::StrCat("cannot set mode 0700 on ",
                                                 file.parent_path().string(), ": ", ec.message()));
    }
  }
  // O_EXCL: when another process creates the file first, use theirs.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, S_IRUSR | S_IWUSR);
  if (fd < 0) {
    if (errno == EEXIST) return absl::OkStatus();
    return absl::UnavailableError(absl::StrCat("cannot create ", path, ": ", std::strerror(errno)));
  }
  // The umask may have cleared bits of 0600; set it exactly.
  const bool chmod_ok = ::fchmod(fd, S_IRUSR | S_IWUSR) == 0;
  const int chmod_errno = errno;
  ::close(fd);
  if (!chmod_ok) {
    return absl::UnavailableError(
        absl::StrCat("cannot set mode 0600 on ", path, ": ", std::strerror(chmod_errno)));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<SQLite::Database>> OpenDatabase(const std::string& path,
                                                               const RegistryOptions& options) {
  return GuardSqlite(absl::StrCat("open registry ", path),
                     [&]() -> absl::StatusOr<std::unique_ptr<SQLite::Database>> {
                       auto db = std::make_unique<SQLite::Database>(path, SQLite::OPEN_READWRITE,
                                                                    options.busy_timeout_ms);
                       db->exec("PRAGMA foreign_keys = ON");
                       // WAL + NORMAL: a commit survives an application crash; a power cut
                       // may lose the last commits but never corrupts the file. FULL also
                       // syncs the WAL on every commit.
                       db->exec(options.synchronous_full ? "PRAGMA synchronous = FULL"
                                                         : "PRAGMA synchronous = NORMAL");
                       return db;
                     });
}

Connection::Connection(std::unique_ptr<SQLite::Database> db, std::unique_ptr<Statements> statements)
    : db_(std::move(db)), statements_(std::move(statements)) {}

absl::StatusOr<std::unique_ptr<Connection>> Connection::Create(
    std::unique_ptr<SQLite::Database> db) {
  SQLite::Database& handle = *db;
  absl::StatusOr<std::unique_ptr<Statements>> statements = GuardSqlite(
      "prepare registry statements", [&]() -> absl::StatusOr<std::unique_ptr<Statements>> {
        return std::make_unique<Statements>(handle);
      });
  if (!statements.ok()) return statements.status();
  return std::unique_ptr<Connection>(new Connection(std::move(db), *std::move(statements)));
}

bool Connection::IsIdle() const { return sqlite3_get_autocommit(db_->getHandle()) != 0; }

ConnectionPool::Lease::Lease(ConnectionPool* pool, std::unique_ptr<Connection> connection)
    : pool_(pool), connection_(std::move(connection)) {}

ConnectionPool::Lease::~Lease() {
  if (connection_ != nullptr) pool_->Release(std::move(connection_));
}

ConnectionPool::ConnectionPool(std::string path, RegistryOptions options,
                               std::unique_ptr<Connection> first)
    : path_(std::move(path)), options_(std::move(options)) {
  idle_.push_back(std::move(first));
}

absl::StatusOr<ConnectionPool::Lease> ConnectionPool::Acquire() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!idle_.empty()) {
      std::unique_ptr<Connection> connection = std::move(idle_.back());
      idle_.pop_back();
      return Lease(this, std::move(connection));
    }
  }
  // Opened outside the lock: opening waits on the file, not on the pool.
  absl::StatusOr<std::unique_ptr<SQLite::Database>> db = OpenDatabase(path_, options_);
  if (!db.ok()) return db.status();
  absl::StatusOr<std::unique_ptr<Connection>> connection = Connection::Create(*std::move(db));
  if (!connection.ok()) return connection.status();
  return Lease(this, *std::move(connection));
}

void ConnectionPool::Release(std::unique_ptr<Connection> connection) {
  // A connection stuck in a transaction (a failed ROLLBACK) is not reused.
  if (connection->IsIdle()) {
    std::lock_guard<std::mutex> lock(mu_);
    if (static_cast<int>(idle_.size()) < options_.max_idle_connections) {
      idle_.push_back(std::move(connection));
      return;
    }
  }
  // Surplus or broken: `connection` closes here, outside the lock.
}

}  // namespace gyrocomp::registry_internal
