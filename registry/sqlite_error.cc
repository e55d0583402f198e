#include "registry/sqlite_error.h"

#include <sqlite3.h>

#include <string>

namespace gyrocomp::registry_internal {
namespace {

absl::StatusCode CodeFor(int extended_code) {
  switch (extended_code) {
    case SQLITE_CONSTRAINT_UNIQUE:
    case SQLITE_CONSTRAINT_PRIMARYKEY:
      return absl::StatusCode::kAlreadyExists;
    case SQLITE_CONSTRAINT_CHECK:
    case SQLITE_CONSTRAINT_NOTNULL:
      return absl::StatusCode::kInvalidArgument;
    default:
      break;
  }
  // SQLiteCpp reports its own misuse errors with code -1.
  if (extended_code < 0) return absl::StatusCode::kInternal;
  switch (extended_code & 0xFF) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_CANTOPEN:
      return absl::StatusCode::kUnavailable;
    case SQLITE_FULL:
      return absl::StatusCode::kResourceExhausted;
    case SQLITE_TOOBIG:
      return absl::StatusCode::kInvalidArgument;
    case SQLITE_CONSTRAINT:
    case SQLITE_NOTADB:
    case SQLITE_READONLY:
      return absl::StatusCode::kFailedPrecondition;
    case SQLITE_CORRUPT:
      return absl::StatusCode::kDataLoss;
    default:
      return absl::StatusCode::kInternal;
  }
}

}  // namespace

absl::Status StatusFromSqliteCode(int extended_code, absl::string_view message,
                                  absl::string_view what) {
  return absl::Status(CodeFor(extended_code),
                      absl::StrCat(what, ": sqlite error ", extended_code, ": ", message));
}

absl::Status StatusFromSqlite(const SQLite::Exception& e, absl::string_view what) {
  int code = e.getExtendedErrorCode();
  if (code < 0) code = e.getErrorCode();
  return StatusFromSqliteCode(code, e.what(), what);
}

}  // namespace gyrocomp::registry_internal
