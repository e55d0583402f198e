#include "local/sample_batch.h"

#include <algorithm>

#include "core/data/sample_channels.h"

namespace gyrocomp {
namespace {

std::vector<double> Slice(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  // Clamped, so a malformed record (a short optional channel) still splits;
  // the receiver then reports the length mismatch.
  end = std::min(end, v.size());
  if (begin >= end) return {};
  return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(begin),
                             v.begin() + static_cast<std::ptrdiff_t>(end));
}

}  // namespace

std::vector<SampleBatch> SplitRecord(const Record& record, std::uint32_t record_index,
                                     int max_samples) {
  std::vector<SampleBatch> batches;
  const std::size_t n = record.size();
  const std::size_t step = static_cast<std::size_t>(std::max(max_samples, 1));
  for (std::size_t begin = 0; begin < n; begin += step) {
    const std::size_t end = std::min(n, begin + step);
    SampleBatch b;
    b.record_index = record_index;
    if (begin == 0) b.record_name = record.name;
    MapSampleChannels(record, b,
                      [&](const std::vector<double>& v) { return Slice(v, begin, end); });
    batches.push_back(std::move(b));
  }
  return batches;
}

}  // namespace gyrocomp
