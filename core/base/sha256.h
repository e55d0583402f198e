#ifndef GYROCOMP_CORE_BASE_SHA256_H_
#define GYROCOMP_CORE_BASE_SHA256_H_

#include <string>
#include <string_view>

namespace gyrocomp {

// SHA-256 (FIPS 180-4, OpenSSL's implementation) of `bytes`: the 32 raw
// digest bytes, or the same as 64 lowercase hex digits. The one home for
// digests in the tree: model and export file checksums, training-data
// fingerprints, bearer-token comparison. Thread-safe; never fails.
std::string Sha256(std::string_view bytes);
std::string Sha256Hex(std::string_view bytes);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_BASE_SHA256_H_
