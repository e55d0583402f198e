#ifndef GYROCOMP_SERVER_HTTP_HTTP_AUTH_H_
#define GYROCOMP_SERVER_HTTP_HTTP_AUTH_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "server/rpc/auth.h"

namespace gyrocomp {

// The parts of an HTTP request that authorisation looks at.
struct HttpCallInfo {
  std::optional<std::string> authorization;  // "Bearer <token>"
  std::optional<std::string> csrf;           // X-Gyrocomp-CSRF
  std::optional<std::string> origin;         // Origin
  std::optional<std::string> fetch_site;     // Sec-Fetch-Site
  std::string host;                          // Host
  bool tls = false;
};

// The console's rule, the gRPC services' tokens and roles plus protection
// against cross-site requests for writes. The token travels in the
// Authorization header (never in a cookie), so a page of another site
// cannot make the browser send it; in addition a write (`write`: alias
// moves, deletes) must carry the header "X-Gyrocomp-CSRF: 1", which a
// cross-site form cannot set and a cross-site script cannot send without
// a CORS preflight the server never grants, and, when the browser names
// an Origin, it must be this server's own ("http(s)://" + Host), and
// Sec-Fetch-Site must not be "cross-site".
// PERMISSION_DENIED naming the missing header or foreign origin; otherwise
// Authorizer::Check's result (UNAUTHENTICATED, PERMISSION_DENIED).
absl::StatusOr<Caller> AuthorizeHttp(const Authorizer& authorizer, const HttpCallInfo& call,
                                     Permission permission, bool write);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_HTTP_HTTP_AUTH_H_
