#include "registry/postgres_connection.h"

#include <endian.h>

#include <bit>
#include <cstring>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"
#include "registry/postgres_error.h"

namespace gyrocomp::registry_internal {
namespace {

std::string ConnectionMessage(PGconn* conn) {
  return std::string(
      absl::StripTrailingAsciiWhitespace(conn != nullptr ? PQerrorMessage(conn) : "out of memory"));
}

}  // namespace

PgResult& PgResult::operator=(PgResult&& other) noexcept {
  if (this != &other) {
    if (result_ != nullptr) PQclear(result_);
    result_ = other.result_;
    other.result_ = nullptr;
  }
  return *this;
}

PgResult::~PgResult() {
  if (result_ != nullptr) PQclear(result_);
}

int PgResult::rows() const { return PQntuples(result_); }

bool PgResult::IsNull(int row, int column) const { return PQgetisnull(result_, row, column) != 0; }

std::int64_t PgResult::Int64(int row, int column) const {
  std::uint64_t big_endian = 0;
  if (PQgetlength(result_, row, column) != sizeof(big_endian)) return 0;
  std::memcpy(&big_endian, PQgetvalue(result_, row, column), sizeof(big_endian));
  return static_cast<std::int64_t>(be64toh(big_endian));
}

std::optional<std::int64_t> PgResult::OptionalInt64(int row, int column) const {
  if (IsNull(row, column)) return std::nullopt;
  return Int64(row, column);
}

double PgResult::Double(int row, int column) const {
  return std::bit_cast<double>(static_cast<std::uint64_t>(Int64(row, column)));
}

std::string PgResult::Bytes(int row, int column) const {
  if (IsNull(row, column)) return std::string();
  return std::string(PQgetvalue(result_, row, column),
                     static_cast<std::size_t>(PQgetlength(result_, row, column)));
}

std::string PgResult::Text(int row, int column) const { return Bytes(row, column); }

PgParams& PgParams::Int64(std::int64_t value) {
  const std::uint64_t big_endian = htobe64(static_cast<std::uint64_t>(value));
  owned_.push_back(std::make_unique<std::string>(reinterpret_cast<const char*>(&big_endian),
                                                 sizeof(big_endian)));
  values_.push_back(owned_.back()->data());
  lengths_.push_back(static_cast<int>(sizeof(big_endian)));
  formats_.push_back(1);
  return *this;
}

PgParams& PgParams::Double(double value) {
  // float8's binary form is the IEEE 754 bits in network byte order, as
  // int8's is the integer's.
  return Int64(std::bit_cast<std::int64_t>(value));
}

PgParams& PgParams::OptionalInt64(std::optional<std::int64_t> value) {
  if (value.has_value()) return Int64(*value);
  values_.push_back(nullptr);  // NULL
  lengths_.push_back(0);
  formats_.push_back(1);
  return *this;
}

PgParams& PgParams::Bytes(absl::string_view value) {
  // libpq wants a non-null pointer for a non-NULL empty value.
  values_.push_back(value.empty() ? "" : value.data());
  lengths_.push_back(static_cast<int>(value.size()));
  formats_.push_back(1);
  return *this;
}

absl::StatusOr<std::unique_ptr<PgConnection>> PgConnection::Connect(
    const std::string& conninfo, const std::vector<PgStatement>& statements) {
  char* parse_error = nullptr;
  PQconninfoOption* parsed = PQconninfoParse(conninfo.c_str(), &parse_error);
  if (parsed == nullptr) {
    std::string why = parse_error != nullptr ? parse_error : "out of memory";
    PQfreemem(parse_error);
    return absl::InvalidArgumentError(absl::StrCat("registry connection string is malformed: ",
                                                   absl::StripTrailingAsciiWhitespace(why)));
  }
  PQconninfoFree(parsed);
  PGconn* conn = PQconnectdb(conninfo.c_str());
  if (conn == nullptr || PQstatus(conn) != CONNECTION_OK) {
    const std::string message = ConnectionMessage(conn);
    const bool auth = message.find("authentication") != std::string::npos ||
                      message.find("password") != std::string::npos;
    // libpq checks option values (port, timeouts) only when connecting.
    const bool malformed = message.find("for connection option") != std::string::npos;
    PQfinish(conn);
    const std::string text = absl::StrCat("cannot connect to the postgresql registry: ", message);
    if (malformed) return absl::InvalidArgumentError(text);
    return auth ? absl::PermissionDeniedError(text) : absl::UnavailableError(text);
  }
  std::unique_ptr<PgConnection> connection(new PgConnection(conn));
  for (const PgStatement& statement : statements) {
    if (absl::Status s = connection->Prepare(statement); !s.ok()) return s;
  }
  return connection;
}

PgConnection::~PgConnection() { PQfinish(conn_); }

absl::Status PgConnection::Prepare(const PgStatement& statement) {
  absl::StatusOr<PgResult> prepared =
      Check(PQprepare(conn_, statement.name, statement.sql, 0, nullptr),
            absl::StrCat("prepare ", statement.name));
  if (prepared.ok()) return absl::OkStatus();
  if (absl::IsUnavailable(prepared.status())) return prepared.status();
  return absl::InternalError(prepared.status().message());
}

absl::StatusOr<PgResult> PgConnection::Check(PGresult* raw, absl::string_view what) {
  PgResult result(raw);
  const ExecStatusType status = raw != nullptr ? PQresultStatus(raw) : PGRES_FATAL_ERROR;
  if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return result;
  if (PQstatus(conn_) == CONNECTION_BAD || raw == nullptr) {
    return absl::UnavailableError(absl::StrCat(
        what, ": connection to the postgresql registry lost: ", ConnectionMessage(conn_)));
  }
  const char* state = PQresultErrorField(raw, PG_DIAG_SQLSTATE);
  const char* message = PQresultErrorField(raw, PG_DIAG_MESSAGE_PRIMARY);
  return StatusFromSqlState(state != nullptr ? state : "",
                            message != nullptr ? message : PQresultErrorMessage(raw), what);
}

absl::StatusOr<PgResult> PgConnection::Exec(const char* sql, absl::string_view what) {
  return Check(PQexec(conn_, sql), what);
}

absl::StatusOr<PgResult> PgConnection::Run(const char* statement, const PgParams& params,
                                           absl::string_view what) {
  return Check(PQexecPrepared(conn_, statement, params.size(), params.values(), params.lengths(),
                              params.formats(),
                              /*resultFormat=*/1),
               what);
}

absl::StatusOr<PgResult> PgConnection::RunSql(const char* sql, const PgParams& params,
                                              absl::string_view what) {
  return Check(PQexecParams(conn_, sql, params.size(), nullptr, params.values(), params.lengths(),
                            params.formats(),
                            /*resultFormat=*/1),
               what);
}

bool PgConnection::IsReusable() const {
  return PQstatus(conn_) == CONNECTION_OK && PQtransactionStatus(conn_) == PQTRANS_IDLE;
}

absl::StatusOr<PgTransaction> PgTransaction::Begin(PgConnection& connection,
                                                   absl::string_view what) {
  absl::StatusOr<PgResult> begun = connection.Exec("BEGIN", what);
  if (!begun.ok()) return begun.status();
  return PgTransaction(&connection);
}

absl::StatusOr<PgTransaction> PgTransaction::BeginSnapshot(PgConnection& connection,
                                                           absl::string_view what) {
  absl::StatusOr<PgResult> begun =
      connection.Exec("BEGIN ISOLATION LEVEL REPEATABLE READ, READ ONLY", what);
  if (!begun.ok()) return begun.status();
  return PgTransaction(&connection);
}

PgTransaction::~PgTransaction() {
  if (connection_ == nullptr) return;
  // Errors ignored: a broken connection is dropped by the pool anyway.
  PQclear(PQexec(connection_->raw(), "ROLLBACK"));
}

absl::Status PgTransaction::Commit(absl::string_view what) {
  PgConnection* connection = connection_;
  connection_ = nullptr;
  absl::StatusOr<PgResult> committed = connection->Exec("COMMIT", what);
  if (!committed.ok() && absl::IsUnavailable(committed.status()) &&
      PQstatus(connection->raw()) == CONNECTION_BAD) {
    // Not retryable: the commit may have happened.
    return absl::UnknownError(absl::StrCat(committed.status().message(),
                                           " (during COMMIT: the write may or may not have been "
                                           "stored; re-read before retrying)"));
  }
  return committed.status();
}

}  // namespace gyrocomp::registry_internal
