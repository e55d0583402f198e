#ifndef GYROCOMP_REGISTRY_SQLITE_ERROR_H_
#define GYROCOMP_REGISTRY_SQLITE_ERROR_H_

// Maps SQLiteCpp exceptions to absl::Status so that no exception leaves
// registry/. Internal to the registry library.

#include <exception>
#include <new>
#include <string>

#include "SQLiteCpp/Exception.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace gyrocomp::registry_internal {

// The status for an SQLite failure while doing `what` ("put version",
// "open registry"):
//   SQLITE_BUSY, SQLITE_LOCKED, SQLITE_CANTOPEN  -> UNAVAILABLE
//   SQLITE_FULL                                  -> RESOURCE_EXHAUSTED
//   SQLITE_TOOBIG                                -> INVALID_ARGUMENT
//   SQLITE_CONSTRAINT_UNIQUE / _PRIMARYKEY       -> ALREADY_EXISTS
//   SQLITE_CONSTRAINT_CHECK / _NOTNULL           -> INVALID_ARGUMENT
//   other SQLITE_CONSTRAINT (foreign key, ...)   -> FAILED_PRECONDITION
//   SQLITE_NOTADB, SQLITE_READONLY               -> FAILED_PRECONDITION
//   SQLITE_CORRUPT                               -> DATA_LOSS
//   anything else                                -> INTERNAL
// The message carries `what` and SQLite's own message.
absl::Status StatusFromSqlite(const SQLite::Exception& e, absl::string_view what);

// Same mapping for a raw SQLite result code (no exception available).
absl::Status StatusFromSqliteCode(int extended_code, absl::string_view message,
                                  absl::string_view what);

// Runs fn() (returning absl::Status or absl::StatusOr<T>) and turns any
// exception it throws into a status, so callers see values only.
template <typename Fn>
auto GuardSqlite(absl::string_view what, Fn&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const SQLite::Exception& e) {
    return StatusFromSqlite(e, what);
  } catch (const std::bad_alloc&) {
    return absl::ResourceExhaustedError(absl::StrCat(what, ": out of memory"));
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat(what, ": ", e.what()));
  }
}

// True for the transient "store is busy" outcome that is worth retrying.
inline bool IsRetryable(const absl::Status& status) { return absl::IsUnavailable(status); }

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_SQLITE_ERROR_H_
