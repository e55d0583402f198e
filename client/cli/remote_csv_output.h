#ifndef GYROCOMP_CLIENT_CLI_REMOTE_CSV_OUTPUT_H_
#define GYROCOMP_CLIENT_CLI_REMOTE_CSV_OUTPUT_H_

#include <ostream>
#include <string>

#include "local/sample_batch.h"

namespace gyrocomp::cli {

// Writes compensated samples as CSV, batch by batch, flushing after each so
// a reader (a plot, `tail -f`) sees rows as soon as the server answered:
//   t_s,bias_hz,intensity_v[,temperature_c][,current_ma][,record],
//   compensated_bias_hz,predicted_drift_hz,live_flags[,drift_sigma_hz]
// the same answer columns as `gyrocomp apply` (live_flags: the
// core/live/sample_flags.h bits as an integer; drift_sigma_hz for a model
// with confidence). Numbers are the shortest text that reads back
// bit-exactly (as WriteCsv), so the output is itself a valid gyrocomp CSV.
class CompensatedCsvWriter {
 public:
  struct Columns {
    bool temperature = false;
    bool current = false;
    bool record = false;  // write the batch's record name as `record`
    bool sigma = false;   // the stream's model has confidence
  };
  CompensatedCsvWriter(std::ostream* out, Columns columns);

  // REQUIRES: `answer` is the compensation of `input` (same length, and
  // drift_sigma_hz too when columns.sigma).
  void Write(const SampleBatch& input, const CompensatedBatch& answer);
  bool ok() const { return out_->good(); }

 private:
  std::ostream* out_;
  Columns columns_;
  bool header_written_ = false;
  std::string record_name_;  // of the current record
  std::int64_t record_index_ = -1;
};

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_REMOTE_CSV_OUTPUT_H_
