#ifndef GYROCOMP_REGISTRY_POSTGRES_ERROR_H_
#define GYROCOMP_REGISTRY_POSTGRES_ERROR_H_

// Maps libpq failures to absl::Status. Internal to the registry library.

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace gyrocomp::registry_internal {

// The status for SQLSTATE `sqlstate` while doing `what` ("put version"):
//   08xxx connection, 57P01..57P03 shutdown / cannot connect now,
//   40001 serialization failure, 40P01 deadlock, 55P03 lock not available,
//   57014 statement timeout                       -> UNAVAILABLE (retryable)
//   53xxx insufficient resources (disk full, ...) -> RESOURCE_EXHAUSTED
//   23505 unique violation                        -> ALREADY_EXISTS
//   22xxx data exception, 23502 not null, 23514 check -> INVALID_ARGUMENT
//   other 23xxx, P0001 raise_exception, 25006 read-only, 42xxx
//                                                 -> FAILED_PRECONDITION
//   XX001, XX002 data / index corrupted           -> DATA_LOSS
//   28xxx authentication                          -> PERMISSION_DENIED
//   anything else                                 -> INTERNAL
// The message carries `what`, the SQLSTATE and the server's message.
absl::Status StatusFromSqlState(absl::string_view sqlstate, absl::string_view message,
                                absl::string_view what);

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_POSTGRES_ERROR_H_
