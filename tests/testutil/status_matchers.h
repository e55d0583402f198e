#ifndef GYROCOMP_TESTS_TESTUTIL_STATUS_MATCHERS_H_
#define GYROCOMP_TESTS_TESTUTIL_STATUS_MATCHERS_H_

// Minimal IsOk()/StatusIs() matchers (Debian's abseil lacks status_matchers.h).

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "gmock/gmock.h"

namespace gyrocomp::testing {

inline const absl::Status& GetStatus(const absl::Status& s) { return s; }
template <typename T>
const absl::Status& GetStatus(const absl::StatusOr<T>& s) {
  return s.status();
}

MATCHER(IsOk, "is OK") {
  const absl::Status& s = GetStatus(arg);
  if (!s.ok()) *result_listener << "status is " << s.ToString();
  return s.ok();
}

MATCHER_P(StatusIs, code,
          "has code " + absl::StatusCodeToString(static_cast<absl::StatusCode>(code))) {
  const absl::Status& s = GetStatus(arg);
  *result_listener << "status is " << s.ToString();
  return s.code() == code;
}

MATCHER_P2(StatusIs, code, message_matcher, "has code and message") {
  const absl::Status& s = GetStatus(arg);
  *result_listener << "status is " << s.ToString();
  return s.code() == code &&
         ::testing::ExplainMatchResult(message_matcher, std::string(s.message()), result_listener);
}

// An OK StatusOr whose value matches `value_matcher`.
MATCHER_P(IsOkAndHolds, value_matcher, "is OK and holds a matching value") {
  if (!arg.ok()) {
    *result_listener << "status is " << arg.status().ToString();
    return false;
  }
  return ::testing::ExplainMatchResult(value_matcher, *arg, result_listener);
}

}  // namespace gyrocomp::testing

#define GYRO_ASSERT_OK_AND_ASSIGN(lhs, expr)                     \
  auto GYRO_CONCAT_(_statusor_, __LINE__) = (expr);              \
  ASSERT_TRUE(GYRO_CONCAT_(_statusor_, __LINE__).ok())           \
      << GYRO_CONCAT_(_statusor_, __LINE__).status().ToString(); \
  lhs = std::move(GYRO_CONCAT_(_statusor_, __LINE__)).value()
#define GYRO_CONCAT_INNER_(a, b) a##b
#define GYRO_CONCAT_(a, b) GYRO_CONCAT_INNER_(a, b)

#endif  // GYROCOMP_TESTS_TESTUTIL_STATUS_MATCHERS_H_
