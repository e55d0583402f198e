#ifndef GYROCOMP_SERVER_RPC_AUTH_H_
#define GYROCOMP_SERVER_RPC_AUTH_H_

#include <grpcpp/server_context.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/base/tokens_file.h"

namespace gyrocomp {

// What a caller may do. A Train that sets the alias "production" needs
// kSetAlias on top of kTrain.
enum class Permission {
  kTrain,
  kCompensate,
  kEvaluate,
  kReadRegistry,  // ListGyros, ListModels, GetModel, ListAliases, AliasHistory
  kExport,
  kSetAlias,
  kDelete,
  kImport,
  kSetScaleFactor,  // SetScaleFactor (GetScaleFactor is kReadRegistry)
  kWatchAlarms,     // WatchAlarms, ListAlarms
};

// Roles of the tokens file:
//   station     train, compensate, evaluate, read the registry, watch drift
//               alarms, set a gyro's scale factor
//   navigation  compensate, read the registry, export models
//   admin       everything (aliases, delete and import too)
enum class Role { kStation, kNavigation, kAdmin };

bool RoleAllows(Role role, Permission permission);
const char* RoleName(Role role);
const char* PermissionName(Permission permission);

// Who is calling.
struct Caller {
  std::string name;  // token name from the tokens file, or "anonymous"
  Role role = Role::kAdmin;
};

// Bearer-token authorisation of every call. The client sends the metadata
// "authorization: Bearer <token>".
//
// Tokens file: one token per line, "TOKEN ROLE NAME" separated by spaces or
// tabs; blank lines and lines starting with '#' are ignored. TOKEN is at
// least 16 printable characters, ROLE is station, navigation or admin, NAME
// (no spaces) identifies the caller in logs and alias history.
//
// Tokens are kept as SHA-256 digests and compared in constant time (every
// stored digest is compared in full, whatever matches).
//
// Without a tokens file the authoriser is open: every call is allowed as
// "anonymous" admin. The server only does that on a loopback address.
//
// Thread-safe (immutable after construction).
// The tokens file's format and CheckTokensFileMode: core/base/tokens_file.h.
class Authorizer {
 public:
  // An authoriser that allows everything.
  static Authorizer Open();
  // Parses a tokens file's text. INVALID_ARGUMENT naming the line for a
  // malformed line, an unknown role, a short token or a duplicate token;
  // also when there is no token at all.
  static absl::StatusOr<Authorizer> FromTokensText(const std::string& text,
                                                   const std::string& source_name);
  // NOT_FOUND when the file cannot be read.
  static absl::StatusOr<Authorizer> FromTokensFile(const std::string& path);

  bool open() const { return open_; }
  std::size_t num_tokens() const { return tokens_.size(); }

  // The caller presenting `authorization` (the metadata value, e.g.
  // "Bearer abc..."; nullopt when absent). UNAUTHENTICATED for a missing,
  // malformed or unknown token; PERMISSION_DENIED naming the role and the
  // permission when the role does not allow it.
  absl::StatusOr<Caller> Check(const std::optional<std::string>& authorization,
                               Permission permission) const;

  // The same, reading the metadata from a server call.
  absl::StatusOr<Caller> Check(const grpc::ServerContextBase& context, Permission permission) const;

 private:
  struct Token {
    std::string digest;  // SHA-256 of the token (core/base/sha256.h)
    Role role;
    std::string name;
  };
  Authorizer(bool open, std::vector<Token> tokens) : open_(open), tokens_(std::move(tokens)) {}

  bool open_;
  std::vector<Token> tokens_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_AUTH_H_
