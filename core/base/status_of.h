#ifndef GYROCOMP_CORE_BASE_STATUS_OF_H_
#define GYROCOMP_CORE_BASE_STATUS_OF_H_

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace gyrocomp {

// The status of an absl::Status or absl::StatusOr<T> alike, for templates
// that handle either (e.g. a retry loop around a call returning one).
inline const absl::Status& StatusOf(const absl::Status& s) { return s; }
template <typename T>
const absl::Status& StatusOf(const absl::StatusOr<T>& s) {
  return s.status();
}

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_BASE_STATUS_OF_H_
