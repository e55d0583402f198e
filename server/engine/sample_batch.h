#ifndef GYROCOMP_SERVER_ENGINE_SAMPLE_BATCH_H_
#define GYROCOMP_SERVER_ENGINE_SAMPLE_BATCH_H_

#include <cstdint>
#include <span>
#include <string_view>

namespace gyrocomp {

// A borrowed view of one wire sample batch (gyrocomp.v1.SampleBatch) so the
// engine can check and use it without copying and without gRPC types. The
// viewed memory must outlive the call it is passed to.
struct SampleBatchView {
  std::uint32_t record_index = 0;     // 0-based record in stream order
  std::string_view record_name;       // optional; first batch of a record
  std::span<const double> t_s;
  std::span<const double> bias_hz;
  std::span<const double> intensity_v;
  std::span<const double> temperature_c;  // empty or same length
  std::span<const double> current_ma;     // empty or same length

  std::size_t size() const { return t_s.size(); }
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_SAMPLE_BATCH_H_
