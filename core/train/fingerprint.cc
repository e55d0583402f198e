#include <bit>
#include <cstdint>

#include "core/base/sha256.h"
#include "core/model/byte_io.h"
#include "core/train/fit.h"

namespace gyrocomp {

std::string FingerprintRecords(const std::vector<Record>& records) {
  // Bit patterns of every sample, with each record's length in front so the
  // record boundaries count; names do not.
  ByteWriter w;
  w.U64(records.size());
  for (const Record& r : records) {
    w.U64(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
      w.F64(r.t_s[i]);
      w.F64(r.bias_hz[i]);
      w.F64(r.intensity_v[i]);
    }
  }
  return Sha256Hex(w.out());
}

}  // namespace gyrocomp
