#ifndef GYROCOMP_REGISTRY_SQLITE_CONNECTION_H_
#define GYROCOMP_REGISTRY_SQLITE_CONNECTION_H_

// One SQLite connection to the registry file plus its prepared statements,
// and a small pool of them. Internal to the registry library.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "SQLiteCpp/Database.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "registry/sqlite_registry.h"
#include "registry/sqlite_statements.h"

namespace gyrocomp::registry_internal {

// Creates the parent directory (mode 0700) when missing and, when the file
// is missing, an empty file with mode 0600 (an existing file or directory
// keeps its mode). SQLite gives the -wal and
// -shm files the mode of the database file.
// NOT_FOUND when the file is missing and !options.create_if_missing;
// UNAVAILABLE when the directory or file cannot be created.
absl::Status PrepareRegistryFile(const std::string& path, const RegistryOptions& options);

// Opens a read-write connection (the file must exist) with the per-connection
// settings: busy_timeout, foreign_keys=ON, synchronous=NORMAL or FULL.
absl::StatusOr<std::unique_ptr<SQLite::Database>> OpenDatabase(const std::string& path,
                                                               const RegistryOptions& options);

// A connection used by one thread at a time.
class Connection {
 public:
  // Takes an open connection to a migrated registry and prepares the
  // statements. INTERNAL when a statement does not prepare.
  static absl::StatusOr<std::unique_ptr<Connection>> Create(std::unique_ptr<SQLite::Database> db);

  SQLite::Database& db() { return *db_; }
  Statements& statements() { return *statements_; }
  // False while a transaction is open (e.g. a ROLLBACK failed); such a
  // connection is not reused.
  bool IsIdle() const;

 private:
  Connection(std::unique_ptr<SQLite::Database> db, std::unique_ptr<Statements> statements);

  std::unique_ptr<SQLite::Database> db_;
  // Declared after db_ so the statements are finalized before it closes.
  std::unique_ptr<Statements> statements_;
};

// Hands out connections to one file: an idle one when there is one,
// otherwise a fresh one. Keeps at most options.max_idle_connections idle.
// Thread-safe.
class ConnectionPool {
 public:
  // A connection on loan; returns it to the pool when destroyed.
  class Lease {
   public:
    Lease(ConnectionPool* pool, std::unique_ptr<Connection> connection);
    Lease(Lease&& other) noexcept = default;
    Lease& operator=(Lease&& other) noexcept = default;
    ~Lease();

    Connection& operator*() { return *connection_; }
    Connection* operator->() { return connection_.get(); }

   private:
    ConnectionPool* pool_;
    std::unique_ptr<Connection> connection_;
  };

  // `first` is an already open connection (the one that migrated the file).
  ConnectionPool(std::string path, RegistryOptions options, std::unique_ptr<Connection> first);

  // UNAVAILABLE / INTERNAL when a new connection cannot be opened.
  absl::StatusOr<Lease> Acquire();

 private:
  void Release(std::unique_ptr<Connection> connection);

  const std::string path_;
  const RegistryOptions options_;
  std::mutex mu_;
  std::vector<std::unique_ptr<Connection>> idle_;  // guarded by mu_
};

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_SQLITE_CONNECTION_H_
