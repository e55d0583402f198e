#ifndef GYROCOMP_TESTS_FUZZ_DIGEST_FIXUP_H_
#define GYROCOMP_TESTS_FUZZ_DIGEST_FIXUP_H_

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "core/base/sha256.h"
#include "core/model/byte_io.h"

namespace gyrocomp::fuzz {

// The model and export formats end in a SHA-256 of every byte before it, so
// almost every mutation of a valid input stops at the checksum. A target
// decodes each input as it is and, in addition, the input with its last 32
// bytes replaced by the digest of the rest, so that mutations reach the
// parser behind the checksum. nullopt for inputs shorter than a digest.
inline std::optional<std::string> WithRecomputedDigest(std::string_view bytes) {
  constexpr std::size_t kDigestBytes = 32;
  if (bytes.size() < kDigestBytes) return std::nullopt;
  const std::string_view body = bytes.substr(0, bytes.size() - kDigestBytes);
  return std::string(body) + Sha256(body);
}

}  // namespace gyrocomp::fuzz

#endif  // GYROCOMP_TESTS_FUZZ_DIGEST_FIXUP_H_
