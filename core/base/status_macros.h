#ifndef GYROCOMP_CORE_BASE_STATUS_MACROS_H_
#define GYROCOMP_CORE_BASE_STATUS_MACROS_H_

// Early-return helpers for absl::Status / absl::StatusOr code paths.

#define GYRO_STATUS_CONCAT_INNER_(a, b) a##b
#define GYRO_STATUS_CONCAT_(a, b) GYRO_STATUS_CONCAT_INNER_(a, b)

// GYRO_RETURN_IF_ERROR(expr): returns the status of `expr` when not OK.
#define GYRO_RETURN_IF_ERROR(expr)               \
  do {                                           \
    const ::absl::Status _gyro_status = (expr);  \
    if (!_gyro_status.ok()) return _gyro_status; \
  } while (false)

// GYRO_ASSIGN_OR_RETURN(auto x, StatusOr-expr): declares/assigns the value
// or returns the error status.
#define GYRO_ASSIGN_OR_RETURN(lhs, expr) \
  GYRO_ASSIGN_OR_RETURN_IMPL_(GYRO_STATUS_CONCAT_(_gyro_or_, __LINE__), lhs, expr)
#define GYRO_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                                \
  if (!tmp.ok()) return tmp.status();               \
  lhs = *std::move(tmp)

#endif  // GYROCOMP_CORE_BASE_STATUS_MACROS_H_
