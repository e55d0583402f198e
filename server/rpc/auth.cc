#include "server/rpc/auth.h"

#include <openssl/crypto.h>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/base/file_io.h"
#include "core/base/sha256.h"

namespace gyrocomp {
namespace {

constexpr std::size_t kMinTokenLength = 16;
constexpr char kBearerPrefix[] = "Bearer ";

std::optional<Role> ParseRole(absl::string_view name) {
  if (name == "station") return Role::kStation;
  if (name == "navigation") return Role::kNavigation;
  if (name == "admin") return Role::kAdmin;
  return std::nullopt;
}

}  // namespace

bool RoleAllows(Role role, Permission permission) {
  switch (role) {
    case Role::kAdmin:
      return true;
    case Role::kStation:
      return permission == Permission::kTrain || permission == Permission::kCompensate ||
             permission == Permission::kEvaluate || permission == Permission::kReadRegistry ||
             permission == Permission::kSetScaleFactor || permission == Permission::kWatchAlarms;
    case Role::kNavigation:
      return permission == Permission::kCompensate || permission == Permission::kReadRegistry ||
             permission == Permission::kExport;
  }
  return false;
}

const char* RoleName(Role role) {
  switch (role) {
    case Role::kStation:
      return "station";
    case Role::kNavigation:
      return "navigation";
    case Role::kAdmin:
      return "admin";
  }
  return "unknown";
}

const char* PermissionName(Permission permission) {
  switch (permission) {
    case Permission::kTrain:
      return "train";
    case Permission::kCompensate:
      return "compensate";
    case Permission::kEvaluate:
      return "evaluate";
    case Permission::kReadRegistry:
      return "read the registry";
    case Permission::kExport:
      return "export models";
    case Permission::kSetAlias:
      return "set aliases";
    case Permission::kDelete:
      return "delete models";
    case Permission::kImport:
      return "import models";
    case Permission::kSetScaleFactor:
      return "set scale factors";
    case Permission::kWatchAlarms:
      return "watch drift alarms";
  }
  return "unknown";
}

Authorizer Authorizer::Open() { return Authorizer(true, {}); }

absl::StatusOr<Authorizer> Authorizer::FromTokensText(const std::string& text,
                                                      const std::string& source_name) {
  std::vector<Token> tokens;
  for (const TokensFileLine& line : SplitTokensFile(text)) {
    const std::vector<absl::string_view>& fields = line.fields;
    const std::string where = absl::StrCat(source_name, ":", line.line_number);
    if (fields.size() != 3) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": expected \"TOKEN ROLE NAME\", found ", fields.size(), " fields"));
    }
    if (fields[0].size() < kMinTokenLength) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": token is shorter than ", kMinTokenLength, " characters"));
    }
    std::optional<Role> role = ParseRole(fields[1]);
    if (!role.has_value()) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": unknown role \"", fields[1], "\" (", kTokenRoles, ")"));
    }
    Token token{Sha256(std::string(fields[0])), *role, std::string(fields[2])};
    for (const Token& other : tokens) {
      if (other.digest == token.digest) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": duplicate token"));
      }
    }
    tokens.push_back(std::move(token));
  }
  if (tokens.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(source_name, ": no tokens"));
  }
  return Authorizer(false, std::move(tokens));
}

absl::StatusOr<Authorizer> Authorizer::FromTokensFile(const std::string& path) {
  absl::StatusOr<std::string> text = ReadFile(path);
  if (!text.ok()) return absl::NotFoundError(absl::StrCat("cannot read tokens file ", path));
  return FromTokensText(*text, path);
}

absl::StatusOr<Caller> Authorizer::Check(const std::optional<std::string>& authorization,
                                         Permission permission) const {
  if (open_) return Caller{"anonymous", Role::kAdmin};
  if (!authorization.has_value()) {
    return absl::UnauthenticatedError(
        "missing bearer token (metadata \"authorization: Bearer <token>\")");
  }
  if (!absl::StartsWith(*authorization, kBearerPrefix)) {
    return absl::UnauthenticatedError("authorization metadata is not \"Bearer <token>\"");
  }
  const std::string presented =
      Sha256(std::string_view(*authorization).substr(sizeof(kBearerPrefix) - 1));
  // Compare against every token in full so the time taken does not depend
  // on which token (if any) matches or on how much of it matches.
  const Token* match = nullptr;
  for (const Token& token : tokens_) {
    const bool equal = CRYPTO_memcmp(token.digest.data(), presented.data(), presented.size()) == 0;
    if (equal) match = &token;
  }
  if (match == nullptr) return absl::UnauthenticatedError("unknown bearer token");
  if (!RoleAllows(match->role, permission)) {
    return absl::PermissionDeniedError(absl::StrCat("token \"", match->name, "\" has role ",
                                                    RoleName(match->role), ", which may not ",
                                                    PermissionName(permission)));
  }
  return Caller{match->name, match->role};
}

absl::StatusOr<Caller> Authorizer::Check(const grpc::ServerContextBase& context,
                                         Permission permission) const {
  std::optional<std::string> value;
  const auto& metadata = context.client_metadata();
  auto it = metadata.find("authorization");
  if (it != metadata.end()) value = std::string(it->second.data(), it->second.size());
  return Check(value, permission);
}

}  // namespace gyrocomp
