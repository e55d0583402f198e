#ifndef GYROCOMP_REGISTRY_POSTGRES_CONNECTION_H_
#define GYROCOMP_REGISTRY_POSTGRES_CONNECTION_H_

// A libpq connection with the registry's prepared statements, its query
// results and parameters, as RAII values with absl::Status errors. Internal
// to the registry library.
//
// Parameters and results travel in libpq's binary format: bigint as 8-byte
// big-endian, text and bytea as their raw bytes, so text fields keep every
// byte (NULs included, stored as bytea) and no value is ever spliced into
// SQL text.

#include <libpq-fe.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace gyrocomp::registry_internal {

// Owns one PGresult.
class PgResult {
 public:
  explicit PgResult(PGresult* result) : result_(result) {}
  PgResult(PgResult&& other) noexcept : result_(other.result_) { other.result_ = nullptr; }
  PgResult& operator=(PgResult&& other) noexcept;
  ~PgResult();

  int rows() const;
  bool IsNull(int row, int column) const;
  // REQUIRES: a binary bigint column (int8), not NULL.
  std::int64_t Int64(int row, int column) const;
  std::optional<std::int64_t> OptionalInt64(int row, int column) const;
  // REQUIRES: a binary double precision column (float8), not NULL.
  double Double(int row, int column) const;
  // Raw bytes of a binary text or bytea column ("" for NULL).
  std::string Bytes(int row, int column) const;
  // A column of a text-format result (simple queries).
  std::string Text(int row, int column) const;

 private:
  PGresult* result_;
};

// Parameters of one prepared statement execution, all in binary format.
// Byte parameters point at the caller's buffer (no copy): it must outlive
// the execution.
class PgParams {
 public:
  PgParams& Int64(std::int64_t value);
  PgParams& OptionalInt64(std::optional<std::int64_t> value);
  // A double precision (float8), bit for bit.
  PgParams& Double(double value);
  // text or bytea, byte for byte.
  PgParams& Bytes(absl::string_view value);

  int size() const { return static_cast<int>(values_.size()); }
  const char* const* values() const { return values_.data(); }
  const int* lengths() const { return lengths_.data(); }
  const int* formats() const { return formats_.data(); }

 private:
  // Stable storage for encoded integers (deque-like: never reallocated
  // after values_ points into it, since each gets its own string).
  std::vector<std::unique_ptr<std::string>> owned_;
  std::vector<const char*> values_;
  std::vector<int> lengths_;
  std::vector<int> formats_;
};

// One named statement prepared on every connection.
struct PgStatement {
  const char* name;
  const char* sql;
};

// One connection, used by one thread at a time.
class PgConnection {
 public:
  // Connects with `conninfo` (a postgresql:// URI or key=value string) and
  // prepares `statements`. UNAVAILABLE when the server cannot be reached,
  // PERMISSION_DENIED when authentication fails, INVALID_ARGUMENT for a
  // malformed conninfo, INTERNAL when a statement does not prepare.
  static absl::StatusOr<std::unique_ptr<PgConnection>> Connect(
      const std::string& conninfo, const std::vector<PgStatement>& statements);
  ~PgConnection();
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  // Runs SQL text without parameters (DDL, BEGIN, COMMIT); text results.
  absl::StatusOr<PgResult> Exec(const char* sql, absl::string_view what);
  // Runs a prepared statement; binary results.
  absl::StatusOr<PgResult> Run(const char* statement, const PgParams& params,
                               absl::string_view what);
  // Runs one-off SQL with parameters (unnamed statement); binary results.
  absl::StatusOr<PgResult> RunSql(const char* sql, const PgParams& params, absl::string_view what);
  // Prepares one more statement on this connection.
  absl::Status Prepare(const PgStatement& statement);

  // False once the connection broke or was left inside a transaction; such
  // a connection is not reused.
  bool IsReusable() const;
  PGconn* raw() { return conn_; }

 private:
  explicit PgConnection(PGconn* conn) : conn_(conn) {}
  absl::StatusOr<PgResult> Check(PGresult* result, absl::string_view what);

  PGconn* conn_;
};

// BEGIN on construction; ROLLBACK on destruction unless Commit() succeeded.
class PgTransaction {
 public:
  // REQUIRES: `connection` outlives the transaction.
  static absl::StatusOr<PgTransaction> Begin(PgConnection& connection, absl::string_view what);
  // A REPEATABLE READ, READ ONLY transaction: every statement in it reads
  // one snapshot, whatever other sessions commit meanwhile.
  static absl::StatusOr<PgTransaction> BeginSnapshot(PgConnection& connection,
                                                     absl::string_view what);
  PgTransaction(PgTransaction&& other) noexcept : connection_(other.connection_) {
    other.connection_ = nullptr;
  }
  PgTransaction& operator=(PgTransaction&&) = delete;
  ~PgTransaction();

  // COMMIT. A failure here whose cause is a broken connection leaves the
  // outcome unknown (the commit may have reached the server).
  absl::Status Commit(absl::string_view what);

 private:
  explicit PgTransaction(PgConnection* connection) : connection_(connection) {}
  PgConnection* connection_;
};

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_POSTGRES_CONNECTION_H_
