// libFuzzer target: the model codec decoder (core/model/model_codec.h) on
// arbitrary bytes. A model it accepts re-encodes to bytes that decode to
// the same encoding.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/model/model_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<gyrocomp::Model> model = gyrocomp::DecodeModel(bytes);
  if (!model.ok()) return 0;
  const std::string encoded = gyrocomp::EncodeModel(*model);
  absl::StatusOr<gyrocomp::Model> again = gyrocomp::DecodeModel(encoded);
  if (!again.ok() || gyrocomp::EncodeModel(*again) != encoded) std::abort();
  return 0;
}
