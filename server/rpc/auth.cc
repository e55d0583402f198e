#include "server/rpc/auth.h"

#include <openssl/crypto.h>
#include <openssl/evp.h>

#include <fstream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "server/rpc/private_file.h"

namespace gyrocomp {
namespace {

constexpr std::size_t kMinTokenLength = 16;
constexpr char kBearerPrefix[] = "Bearer ";

std::array<unsigned char, 32> Digest(absl::string_view token) {
  std::array<unsigned char, 32> out{};
  unsigned int len = 0;
  EVP_Digest(token.data(), token.size(), out.data(), &len, EVP_sha256(), nullptr);
  return out;
}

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
             permission == Permission::kSetScaleFactor;
    case Role::kNavigation:
      return permission == Permission::kCompensate || permission == Permission::kReadRegistry ||
             permission == Permission::kExport;
  }
  return false;
}

const char* RoleName(Role role) {
  switch (role) {
    case Role::kStation: return "station";
    case Role::kNavigation: return "navigation";
    case Role::kAdmin: return "admin";
  }
  return "unknown";
}

const char* PermissionName(Permission permission) {
  switch (permission) {
    case Permission::kTrain: return "train";
    case Permission::kCompensate: return "compensate";
    case Permission::kEvaluate: return "evaluate";
    case Permission::kReadRegistry: return "read the registry";
    case Permission::kExport: return "export models";
    case Permission::kSetAlias: return "set aliases";
    case Permission::kDelete: return "delete models";
    case Permission::kImport: return "import models";
    case Permission::kSetScaleFactor: return "set scale factors";
  }
  return "unknown";
}

absl::Status CheckTokensFileMode(const std::string& path) {
  return CheckPrivateFileMode({.path = path,
                               .what = "tokens file",
                               .secret = "the bearer tokens",
                               .allow_flag = "--allow-readable-tokens-file"});
}

Authorizer Authorizer::Open() { return Authorizer(true, {}); }

absl::StatusOr<Authorizer> Authorizer::FromTokensText(const std::string& text,
                                                      const std::string& source_name) {
  std::vector<Token> tokens;
  int line_number = 0;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    ++line_number;
    line = absl::StripAsciiWhitespace(line);
    if (line.empty() || line[0] == '#') continue;
    std::vector<absl::string_view> fields =
        absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    const std::string where = absl::StrCat(source_name, ":", line_number);
    if (fields.size() != 3) {
      return absl::InvalidArgumentError(absl::StrCat(
          where, ": expected \"TOKEN ROLE NAME\", found ", fields.size(), " fields"));
    }
    if (fields[0].size() < kMinTokenLength) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": token is shorter than ",
                                                     kMinTokenLength, " characters"));
    }
    std::optional<Role> role = ParseRole(fields[1]);
    if (!role.has_value()) {
      return absl::InvalidArgumentError(absl::StrCat(
          where, ": unknown role \"", fields[1], "\" (station, navigation or admin)"));
    }
    Token token{Digest(fields[0]), *role, std::string(fields[2])};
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
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read tokens file ", path));
  std::stringstream text;
  text << in.rdbuf();
  return FromTokensText(text.str(), path);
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
  const auto presented = Digest(absl::string_view(*authorization).substr(sizeof(kBearerPrefix) - 1));
  // Compare against every token in full so the time taken does not depend
  // on which token (if any) matches or on how much of it matches.
  const Token* match = nullptr;
  for (const Token& token : tokens_) {
    const bool equal =
        CRYPTO_memcmp(token.digest.data(), presented.data(), presented.size()) == 0;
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
