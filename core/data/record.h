#ifndef GYROCOMP_CORE_DATA_RECORD_H_
#define GYROCOMP_CORE_DATA_RECORD_H_

#include <cstddef>
#include <string>
#include <vector>

#include "absl/status/status.h"

namespace gyrocomp {

// One bench run of one gyro, stored column by column (the same shape as the
// wire's columnar batches). Differences and compensation state never cross a
// record boundary.
//
// Invariant after Validate(): t_s, bias_hz and intensity_v have equal length,
// every value is finite and t_s is strictly increasing. temperature_c and
// current_ma are either empty (not measured) or the same length.
struct Record {
  std::string name;                   // file name or "record N"; used in errors
  std::vector<double> t_s;            // sample time, seconds
  std::vector<double> bias_hz;        // gyro bias (beat-frequency null), Hz
  std::vector<double> intensity_v;    // light-intensity monitor, volts
  std::vector<double> temperature_c;  // optional block temperature, deg C
  std::vector<double> current_ma;     // optional discharge current, mA

  std::size_t size() const { return t_s.size(); }
  bool empty() const { return t_s.empty(); }
};

// Checks the invariant above. Returns OK, or INVALID_ARGUMENT naming the
// record, the sample index and the field ("record 'a.csv', sample 118:
// intensity_v is NaN"). min_samples: fewer samples is INVALID_ARGUMENT too.
absl::Status ValidateRecord(const Record& record, std::size_t min_samples = 1);

// The record's sample period: the median spacing of t_s, so a dropped
// sample or a gap does not move it (the mean would). Training stores it in
// the model and scoring compares against it (core/live/evaluate.h).
// REQUIRES: record.size() >= 2.
double MedianSamplePeriod(const Record& record);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_RECORD_H_
