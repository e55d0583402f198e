// libFuzzer target: the model codec decoder (core/model/model_codec.h) on
// arbitrary bytes. A model it accepts re-encodes to bytes that decode to
// the same encoding.
//
// Each input is decoded as it is and with its checksum recomputed
// (tests/fuzz/digest_fixup.h).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/model/model_codec.h"
#include "tests/fuzz/digest_fixup.h"

namespace {

void DecodeAndRoundTrip(std::string_view bytes) {
  absl::StatusOr<gyrocomp::Model> model = gyrocomp::DecodeModel(bytes);
  if (!model.ok()) return;
  const std::string encoded = gyrocomp::EncodeModel(*model);
  absl::StatusOr<gyrocomp::Model> again = gyrocomp::DecodeModel(encoded);
  if (!again.ok() || gyrocomp::EncodeModel(*again) != encoded) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  DecodeAndRoundTrip(bytes);
  if (const auto fixed = gyrocomp::fuzz::WithRecomputedDigest(bytes)) DecodeAndRoundTrip(*fixed);
  return 0;
}
