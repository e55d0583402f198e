#include "registry/page_token.h"

#include <limits>

#include "absl/strings/escaping.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace gyrocomp::registry_internal {
namespace {

constexpr absl::string_view kGyroPrefix = "g1:";
constexpr absl::string_view kModelPrefix = "m1:";

absl::Status BadToken(absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat(
      "malformed page_token (", why, "); pass the next_page_token of the previous page"));
}

// The payload after `prefix`, or INVALID_ARGUMENT.
absl::StatusOr<std::string> Unwrap(const std::string& token, absl::string_view prefix) {
  std::string payload;
  if (!absl::WebSafeBase64Unescape(token, &payload)) {
    return BadToken("not base64");
  }
  if (!absl::StartsWith(payload, prefix)) {
    return BadToken("not a token of this listing");
  }
  return payload.substr(prefix.size());
}

}  // namespace

absl::StatusOr<int> EffectivePageSize(const PageRequest& page) {
  if (page.page_size < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("page_size is ", page.page_size, "; must be >= 0"));
  }
  if (page.page_size == 0) return kDefaultPageSize;
  return page.page_size > kMaxPageSize ? kMaxPageSize : page.page_size;
}

std::string EncodeGyroPageToken(const std::string& last_serial) {
  return absl::WebSafeBase64Escape(absl::StrCat(kGyroPrefix, last_serial));
}

absl::StatusOr<std::string> DecodeGyroPageToken(const std::string& token) {
  if (token.empty()) return std::string();
  absl::StatusOr<std::string> serial = Unwrap(token, kGyroPrefix);
  if (!serial.ok()) return serial.status();
  if (!ValidateSerial(*serial).ok()) return BadToken("bad serial");
  return serial;
}

std::string EncodeModelPageToken(const std::string& serial, std::int64_t last_version) {
  return absl::WebSafeBase64Escape(absl::StrCat(kModelPrefix, last_version, ":", serial));
}

absl::StatusOr<std::int64_t> DecodeModelPageToken(const std::string& token,
                                                  const std::string& serial) {
  if (token.empty()) return std::numeric_limits<std::int64_t>::max();
  absl::StatusOr<std::string> payload = Unwrap(token, kModelPrefix);
  if (!payload.ok()) return payload.status();
  const std::size_t colon = payload->find(':');
  if (colon == std::string::npos) return BadToken("no version");
  std::int64_t version = 0;
  if (!absl::SimpleAtoi(absl::string_view(*payload).substr(0, colon), &version) || version < 1) {
    return BadToken("bad version");
  }
  if (payload->substr(colon + 1) != serial) {
    return BadToken("token of another serial's listing");
  }
  return version;
}

}  // namespace gyrocomp::registry_internal
