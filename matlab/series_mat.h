#ifndef GYROCOMP_MATLAB_SERIES_MAT_H_
#define GYROCOMP_MATLAB_SERIES_MAT_H_

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/data/record.h"
#include "core/live/live_compensator.h"
#include "core/live/live_score.h"
#include "matlab/mat_value.h"

namespace gyrocomp::matlab {

// Compensated samples of one or more records, gathered for a .mat file (a
// .mat file is written whole, so the samples are kept until then). The
// columns are the CSV output's (client/cli/remote_csv_output.h), under the
// same names.
class CompensatedSeries {
 public:
  // Appends samples of record `record_name`, a new record when
  // `record_index` differs from the last call's. REQUIRES: every span the size of t_s,
  // temperature_c / current_ma / drift_sigma_hz empty or that size too, and
  // each of them empty or not the same in every call.
  struct Samples {
    std::span<const double> t_s, bias_hz, intensity_v, temperature_c, current_ma;
    std::span<const double> compensated_bias_hz, predicted_drift_hz, drift_sigma_hz;
    std::span<const std::uint32_t> live_flags;
  };
  void Append(std::int64_t record_index, const std::string& record_name, const Samples& samples);

  std::size_t size() const { return t_s_.size(); }

  // The struct: record_names (records x 1 cell of char), record (n x 1,
  // 1-based index into record_names), t_s, bias_hz, intensity_v,
  // [temperature_c], [current_ma], compensated_bias_hz, predicted_drift_hz,
  // live_flags (the core/live/sample_flags.h bits as doubles), and
  // [drift_sigma_hz] for a model with confidence; n x 1 columns.
  MatValue ToMat() const;

 private:
  std::vector<std::string> record_names_;
  std::int64_t last_record_index_ = -1;
  std::vector<double> record_, t_s_, bias_hz_, intensity_v_, temperature_c_, current_ma_;
  std::vector<double> compensated_bias_hz_, predicted_drift_hz_, live_flags_, drift_sigma_hz_;
};

// `gyrocomp apply`'s record and live run as CompensatedSeries::ToMat gives
// them.
MatValue LiveRunSeriesToMat(const Record& record, const LiveRun& run);

// The live path's inputs to the model for one record (LiveDecisionLog) and
// the options it ran with, so the drift can be reproduced from the model's
// weights: decided_intensity_v (K x 1, V), decided_through (n x 1: the
// answer of raw sample j used the first decided_through(j) values),
// feature_restarts (0-based positions in decided_intensity_v before which
// the features restarted), and options (LiveOptions, the intensity guard's
// in options.intensity).
MatValue LiveLogToMat(const LiveDecisionLog& log, const LiveOptions& options);

}  // namespace gyrocomp::matlab

#endif  // GYROCOMP_MATLAB_SERIES_MAT_H_
