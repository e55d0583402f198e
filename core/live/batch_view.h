#ifndef GYROCOMP_CORE_LIVE_BATCH_VIEW_H_
#define GYROCOMP_CORE_LIVE_BATCH_VIEW_H_

#include <cstdint>
#include <span>
#include <string_view>

namespace gyrocomp {

// A borrowed view of one batch of samples of one record, column by column
// (the shape of gyrocomp.v1.SampleBatch and of the client's SampleBatch), so
// the live path can check and use it without copying and without gRPC types.
// The viewed memory must outlive the call it is passed to.
struct BatchView {
  std::uint32_t record_index = 0;         // 0-based record in stream order
  std::string_view record_name;           // optional; first batch of a record
  std::span<const double> t_s;            // sample time, s
  std::span<const double> bias_hz;        // measured bias, Hz
  std::span<const double> intensity_v;    // light-intensity monitor, V
  std::span<const double> temperature_c;  // empty or same length, deg C
  std::span<const double> current_ma;     // empty or same length, mA

  std::size_t size() const { return t_s.size(); }
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_LIVE_BATCH_VIEW_H_
