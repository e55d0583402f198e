#ifndef GYROCOMP_CLIENT_CLI_REMOTE_FOLLOW_H_
#define GYROCOMP_CLIENT_CLI_REMOTE_FOLLOW_H_

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "local/sample_batch.h"

namespace gyrocomp::cli {

// Reads a CSV file that a bench is still writing, like `tail -f` from the
// first line: each Poll() returns the complete rows appended since the last
// one; a line without its newline yet waits for the next Poll().
//
// Format as core/data/csv.h (header row; t_s, bias_hz, intensity_v
// required; temperature_c, current_ma and record optional; other columns
// ignored). Rows of one `record` id are one record; a new id starts the
// next record (record_index + 1). Errors are INVALID_ARGUMENT naming file,
// line and column, like the batch reader's; DATA_LOSS when the file shrinks
// (it was truncated or replaced).
//
// Not thread-safe.
class CsvFollower {
 public:
  // NOT_FOUND when the file does not exist.
  static absl::StatusOr<std::unique_ptr<CsvFollower>> Open(const std::string& path);

  // New rows as batches in file order (one per record run; empty when
  // nothing new). Batch record names are the record ids, or the file name
  // without a record column.
  absl::StatusOr<std::vector<SampleBatch>> Poll();

  bool header_seen() const { return !columns_.empty(); }
  bool has_temperature() const { return col_temperature_ >= 0; }
  bool has_current() const { return col_current_ >= 0; }
  bool has_record_column() const { return col_record_ >= 0; }
  std::int64_t rows_read() const { return rows_read_; }

 private:
  explicit CsvFollower(std::string path) : path_(std::move(path)) {}
  absl::Status ParseHeader(const std::string& line);
  absl::Status ParseRow(const std::string& line, std::vector<SampleBatch>* out);
  absl::Status Error(const std::string& column, const std::string& what) const;

  std::string path_;
  std::ifstream in_;
  std::uint64_t offset_ = 0;  // bytes consumed (complete lines)
  std::string pending_;       // a line whose newline has not arrived
  std::int64_t line_ = 0;     // 1-based number of the last complete line
  std::vector<std::string> columns_;
  int col_t_ = -1, col_bias_ = -1, col_intensity_ = -1;
  int col_temperature_ = -1, col_current_ = -1, col_record_ = -1;
  std::int64_t rows_read_ = 0;
  std::int64_t record_index_ = -1;
  std::string record_id_;
  double last_t_s_ = 0.0;
};

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_REMOTE_FOLLOW_H_
