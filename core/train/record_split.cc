#include "core/train/record_split.h"

#include <cmath>

namespace gyrocomp {
namespace {

std::vector<double> Slice(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  if (v.empty()) return {};
  return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(begin),
                             v.begin() + static_cast<std::ptrdiff_t>(end));
}

}  // namespace

Record SliceRecord(const Record& r, std::size_t begin, std::size_t end) {
  Record out;
  out.name = r.name;
  out.t_s = Slice(r.t_s, begin, end);
  out.bias_hz = Slice(r.bias_hz, begin, end);
  out.intensity_v = Slice(r.intensity_v, begin, end);
  out.temperature_c = Slice(r.temperature_c, begin, end);
  out.current_ma = Slice(r.current_ma, begin, end);
  return out;
}

RecordSplit SplitRecords(const std::vector<Record>& records, double validation_fraction) {
  RecordSplit split;
  for (const Record& r : records) {
    const std::size_t n = r.size();
    const auto tail =
        static_cast<std::size_t>(std::floor(validation_fraction * static_cast<double>(n)));
    if (tail >= kMinHeldOutSamples && n - tail >= kMinHeldOutSamples) {
      split.train.push_back(SliceRecord(r, 0, n - tail));
      split.held_out.push_back(SliceRecord(r, n - tail, n));
    } else {
      split.train.push_back(r);
    }
  }
  return split;
}

}  // namespace gyrocomp
