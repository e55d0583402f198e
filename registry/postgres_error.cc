#include "registry/postgres_error.h"

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"

namespace gyrocomp::registry_internal {
namespace {

absl::StatusCode CodeFor(absl::string_view state) {
  using absl::StartsWith;
  if (state == "23505") return absl::StatusCode::kAlreadyExists;
  if (state == "23502" || state == "23514" || StartsWith(state, "22")) {
    return absl::StatusCode::kInvalidArgument;
  }
  if (StartsWith(state, "08") || state == "57P01" || state == "57P02" || state == "57P03" ||
      state == "40001" || state == "40P01" || state == "55P03" || state == "57014") {
    return absl::StatusCode::kUnavailable;
  }
  if (StartsWith(state, "53")) return absl::StatusCode::kResourceExhausted;
  if (StartsWith(state, "23") || state == "P0001" || state == "25006" || StartsWith(state, "42")) {
    return absl::StatusCode::kFailedPrecondition;
  }
  if (state == "XX001" || state == "XX002") return absl::StatusCode::kDataLoss;
  if (StartsWith(state, "28")) return absl::StatusCode::kPermissionDenied;
  return absl::StatusCode::kInternal;
}

}  // namespace

absl::Status StatusFromSqlState(absl::string_view sqlstate, absl::string_view message,
                                absl::string_view what) {
  return absl::Status(CodeFor(sqlstate), absl::StrCat(what, ": postgresql error ", sqlstate, ": ",
                                                      absl::StripTrailingAsciiWhitespace(message)));
}

}  // namespace gyrocomp::registry_internal
