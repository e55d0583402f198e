#include "registry/registry_change.h"

#include <string>
#include <vector>

#include "absl/strings/escaping.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "registry/model_registry.h"

namespace gyrocomp {
namespace {

absl::Status Malformed(const std::string& text, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat(
      "registry change \"", absl::CHexEscape(text.substr(0, 200)), "\" is malformed: ", why));
}

}  // namespace

std::string EncodeRegistryChange(const RegistryChange& change) {
  switch (change.kind) {
    case RegistryChange::Kind::kVersionAdded:
      return absl::StrCat("put ", change.serial, " ", change.version);
    case RegistryChange::Kind::kAliasMoved:
      return absl::StrCat("alias ", change.serial, " ", change.alias, " ", change.version);
    case RegistryChange::Kind::kVersionDeleted:
      return absl::StrCat("delete ", change.serial, " ", change.version);
  }
  return std::string();
}

absl::StatusOr<RegistryChange> DecodeRegistryChange(const std::string& text) {
  const std::vector<std::string> parts = absl::StrSplit(text, ' ');
  RegistryChange change;
  std::size_t expected_parts = 3;
  if (parts[0] == "put") {
    change.kind = RegistryChange::Kind::kVersionAdded;
  } else if (parts[0] == "alias") {
    change.kind = RegistryChange::Kind::kAliasMoved;
    expected_parts = 4;
  } else if (parts[0] == "delete") {
    change.kind = RegistryChange::Kind::kVersionDeleted;
  } else {
    return Malformed(text, "unknown kind");
  }
  if (parts.size() != expected_parts) {
    return Malformed(text, absl::StrCat("expected ", expected_parts, " fields"));
  }
  change.serial = parts[1];
  if (absl::Status s = ValidateSerial(change.serial); !s.ok()) {
    return Malformed(text, s.message());
  }
  if (change.kind == RegistryChange::Kind::kAliasMoved) {
    change.alias = parts[2];
    if (absl::Status s = ValidateAlias(change.alias); !s.ok()) {
      return Malformed(text, s.message());
    }
  }
  if (!absl::SimpleAtoi(parts.back(), &change.version) || change.version < 1) {
    return Malformed(text, "version is not a number >= 1");
  }
  return change;
}

}  // namespace gyrocomp
