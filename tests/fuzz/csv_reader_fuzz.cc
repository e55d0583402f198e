// libFuzzer target: the CSV reader (core/data/csv.h) on arbitrary text.
// Whatever it accepts must satisfy ValidateRecord and survive a write/read
// round trip unchanged.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "core/data/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<std::vector<gyrocomp::Record>> records = gyrocomp::ParseCsv(text, "fuzz.csv");
  if (!records.ok()) return 0;
  for (const gyrocomp::Record& r : *records) {
    if (!gyrocomp::ValidateRecord(r, 3).ok()) std::abort();
    std::ostringstream out;
    gyrocomp::WriteCsv(out, r);
    const std::string written = out.str();
    absl::StatusOr<std::vector<gyrocomp::Record>> again = gyrocomp::ParseCsv(written, "again.csv");
    if (!again.ok() || again->size() != 1 || (*again)[0].t_s != r.t_s ||
        (*again)[0].bias_hz != r.bias_hz || (*again)[0].intensity_v != r.intensity_v) {
      std::abort();
    }
  }
  return 0;
}
