#ifndef GYROCOMP_LOCAL_SAMPLE_BATCH_H_
#define GYROCOMP_LOCAL_SAMPLE_BATCH_H_

#include <cstdint>
#include <string>
#include <vector>

#include "core/data/record.h"

namespace gyrocomp {

// A run of consecutive samples of one record, column by column: the client
// side of gyrocomp.v1.SampleBatch. A stream carries records 0, 1, 2, ... in
// order; each batch continues the current record or starts the next one
// (record_index + 1). Compensation state never crosses a record boundary.
//
// Valid batch: t_s, bias_hz and intensity_v of equal length n >= 1, every
// value finite, t_s strictly increasing within the record (across batches
// too); temperature_c and current_ma empty or of length n. The server and
// LocalCompensator reject anything else with INVALID_ARGUMENT naming the
// record and sample (core/live/record_cursor.h, one set of messages), and a
// record at another sample period than the model's with
// FAILED_PRECONDITION.
struct SampleBatch {
  std::uint32_t record_index = 0;     // 0-based record in stream order
  std::string record_name;            // optional; read from a record's first batch
  std::vector<double> t_s;            // sample time, seconds
  std::vector<double> bias_hz;        // measured bias, Hz
  std::vector<double> intensity_v;    // light-intensity monitor, V
  std::vector<double> temperature_c;  // optional block temperature, deg C
  std::vector<double> current_ma;     // optional discharge current, mA

  std::size_t size() const { return t_s.size(); }
};

// The compensation of one SampleBatch: same length and order.
struct CompensatedBatch {
  std::uint32_t record_index = 0;
  std::vector<double> t_s;                  // echoed sample times, s
  std::vector<double> compensated_bias_hz;  // measured bias - predicted drift, Hz
  std::vector<double> predicted_drift_hz;   // drift since the record began, Hz
  // Per sample, what the live path did (core/live/sample_flags.h bits:
  // held, glitch bridged, stuck, gap bridged, ...).
  std::vector<std::uint32_t> flags;
  // Per sample, the answer's confidence: 1-sigma of the predicted drift's
  // error, Hz; empty when the model gives none.
  std::vector<double> drift_sigma_hz;

  std::size_t size() const { return t_s.size(); }
};

// Splits `record` into batches of at most `max_samples` samples, all with
// `record_index`, the first carrying the record's name. An empty record
// gives no batches. REQUIRES: max_samples >= 1.
std::vector<SampleBatch> SplitRecord(const Record& record, std::uint32_t record_index,
                                     int max_samples);

}  // namespace gyrocomp

#endif  // GYROCOMP_LOCAL_SAMPLE_BATCH_H_
