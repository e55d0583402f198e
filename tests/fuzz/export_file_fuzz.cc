// libFuzzer target: the import path. An export file (core/model/export_file.h) is
// decoded and, when its framing and checksum pass, its model bytes go
// through the model decoder, as ImportExportFile (server/engine/model_transfer.h) does.
//
// Each input is decoded as it is and with its checksum recomputed
// (tests/fuzz/digest_fixup.h).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/model/export_file.h"
#include "core/model/model_codec.h"
#include "tests/fuzz/digest_fixup.h"

namespace {

void DecodeAndRoundTrip(std::string_view bytes) {
  absl::StatusOr<gyrocomp::ExportedModel> file = gyrocomp::DecodeExportFile(bytes);
  if (!file.ok()) return;
  // A file that decodes re-encodes to one that decodes again.
  absl::StatusOr<gyrocomp::ExportedModel> again =
      gyrocomp::DecodeExportFile(gyrocomp::EncodeExportFile(*file));
  if (!again.ok() || again->model_bytes != file->model_bytes) std::abort();
  (void)gyrocomp::DecodeModel(file->model_bytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  DecodeAndRoundTrip(bytes);
  if (const auto fixed = gyrocomp::fuzz::WithRecomputedDigest(bytes)) DecodeAndRoundTrip(*fixed);
  return 0;
}
