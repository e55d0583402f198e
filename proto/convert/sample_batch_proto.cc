#include "proto/convert/sample_batch_proto.h"

#include <algorithm>

namespace gyrocomp {
namespace {

template <typename Repeated>
void Assign(const std::vector<double>& values, Repeated* out) {
  out->Assign(values.begin(), values.end());
}

// values[begin, end), clamped to the vector (an optional channel may be
// empty).
template <typename Repeated>
void AssignSlice(const std::vector<double>& values, std::size_t begin, std::size_t end,
                 Repeated* out) {
  end = std::min(end, values.size());
  if (begin >= end) return;
  out->Assign(values.begin() + static_cast<std::ptrdiff_t>(begin),
              values.begin() + static_cast<std::ptrdiff_t>(end));
}

// fn(channel, its field in `out`) for the five sample channels of `from`
// (a SampleBatch or a Record), in proto field order.
template <typename Samples, typename Fn>
void ForEachChannel(const Samples& from, v1::SampleBatch* out, Fn&& fn) {
  fn(from.t_s, out->mutable_t_s());
  fn(from.bias_hz, out->mutable_bias_hz());
  fn(from.intensity_v, out->mutable_intensity_v());
  fn(from.temperature_c, out->mutable_temperature_c());
  fn(from.current_ma, out->mutable_current_ma());
}

}  // namespace

void ToProto(const SampleBatch& batch, v1::SampleBatch* out) {
  out->set_record_index(batch.record_index);
  if (!batch.record_name.empty()) out->set_record_name(batch.record_name);
  ForEachChannel(batch, out, [](const std::vector<double>& v, auto* field) { Assign(v, field); });
}

void RecordSliceToProto(const Record& record, std::uint32_t record_index, std::size_t begin,
                        std::size_t end, v1::SampleBatch* out) {
  out->set_record_index(record_index);
  if (begin == 0 && !record.name.empty()) out->set_record_name(record.name);
  ForEachChannel(record, out, [&](const std::vector<double>& v, auto* field) {
    AssignSlice(v, begin, end, field);
  });
}

std::vector<v1::SampleBatch> RecordsToBatches(const std::vector<Record>& records,
                                              int batch_samples) {
  const auto step = static_cast<std::size_t>(std::max(batch_samples, 1));
  std::vector<v1::SampleBatch> out;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const Record& r = records[k];
    for (std::size_t begin = 0; begin < r.size(); begin += step) {
      RecordSliceToProto(r, static_cast<std::uint32_t>(k), begin, std::min(r.size(), begin + step),
                         &out.emplace_back());
    }
  }
  return out;
}

}  // namespace gyrocomp
