#ifndef GYROCOMP_REGISTRY_PAGE_TOKEN_H_
#define GYROCOMP_REGISTRY_PAGE_TOKEN_H_

// Opaque keyset page tokens for the registry's listings. A token is the
// web-safe base64 of "<kind>1:<key>", where the key is the last item of the
// previous page; the next page starts strictly after it. Internal to the
// registry library.

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "registry/model_registry.h"

namespace gyrocomp::registry_internal {

inline constexpr int kDefaultPageSize = 100;
inline constexpr int kMaxPageSize = 1000;

// page_size 0 -> kDefaultPageSize; above kMaxPageSize -> kMaxPageSize.
// INVALID_ARGUMENT when negative.
absl::StatusOr<int> EffectivePageSize(const PageRequest& page);

// ListGyros: the key is the last serial of the page.
std::string EncodeGyroPageToken(const std::string& last_serial);
// The last serial, or "" for an empty token (start).
// INVALID_ARGUMENT for a token that was not made by EncodeGyroPageToken.
absl::StatusOr<std::string> DecodeGyroPageToken(const std::string& token);

// ListModels: the key is (serial, last version of the page).
std::string EncodeModelPageToken(const std::string& serial, std::int64_t last_version);
// The last version of the previous page, or INT64_MAX for an empty token.
// INVALID_ARGUMENT for a malformed token or one of another serial's listing.
absl::StatusOr<std::int64_t> DecodeModelPageToken(const std::string& token,
                                                  const std::string& serial);

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_PAGE_TOKEN_H_
