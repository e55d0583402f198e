#include "server/http/http_auth.h"

#include "absl/strings/str_cat.h"

namespace gyrocomp {

absl::StatusOr<Caller> AuthorizeHttp(const Authorizer& authorizer, const HttpCallInfo& call,
                                     Permission permission, bool write) {
  if (write) {
    if (call.csrf.value_or("") != "1") {
      return absl::PermissionDeniedError(
          "a write request needs the header X-Gyrocomp-CSRF: 1 (cross-site protection)");
    }
    const std::string own = absl::StrCat(call.tls ? "https://" : "http://", call.host);
    if (call.origin && *call.origin != own) {
      return absl::PermissionDeniedError(
          absl::StrCat("origin ", *call.origin, " is not this console (", own, ")"));
    }
    if (call.fetch_site.value_or("") == "cross-site") {
      return absl::PermissionDeniedError("cross-site write requests are refused");
    }
  }
  return authorizer.Check(call.authorization, permission);
}

}  // namespace gyrocomp
