#ifndef GYROCOMP_CORE_DATA_CSV_H_
#define GYROCOMP_CORE_DATA_CSV_H_

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"

namespace gyrocomp {

// CSV sample files: a header row; required columns t_s, bias_hz, intensity_v;
// optional temperature_c, current_ma, and record (one file is one record
// unless a `record` column splits it, in order of first appearance); other
// columns are ignored. Errors are INVALID_ARGUMENT and name the source, the
// line (1-based) and the column: missing column, non-numeric cell, NaN/Inf,
// non-increasing t_s inside a record, too few rows, ragged row.
struct CsvReadOptions {
  std::size_t min_rows = 3;  // per record
};

absl::StatusOr<std::vector<Record>> ReadCsv(std::istream& in,
                                            const std::string& source_name,
                                            const CsvReadOptions& options = {});
// NOT_FOUND when the file cannot be opened. Records are named after the file
// (plus "#<record id>" when a record column splits it).
absl::StatusOr<std::vector<Record>> ReadCsvFile(const std::string& path,
                                                const CsvReadOptions& options = {});

// Extra output columns (e.g. compensated_bias_hz), each the record's length.
struct CsvExtraColumn {
  std::string name;
  const std::vector<double>* values;
};

// Writes t_s,bias_hz,intensity_v[,temperature_c][,current_ma][,extras...]
// with round-trip precision (%.17g).
void WriteCsv(std::ostream& out, const Record& record,
              const std::vector<CsvExtraColumn>& extras = {});
absl::Status WriteCsvFile(const std::string& path, const Record& record,
                          const std::vector<CsvExtraColumn>& extras = {});

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_CSV_H_
