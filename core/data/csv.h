#ifndef GYROCOMP_CORE_DATA_CSV_H_
#define GYROCOMP_CORE_DATA_CSV_H_

#include <cstddef>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/data/record.h"

namespace gyrocomp {

// CSV sample files.
//
// Format read:
//  - Line 1 is the header row (a UTF-8 byte order mark before it is skipped).
//    Cells are separated by ',', surrounding spaces and tabs are trimmed,
//    names are case-sensitive and columns may come in any order.
//  - Required columns t_s, bias_hz, intensity_v; optional temperature_c,
//    current_ma and record. Any other column is ignored (never parsed).
//  - Every data row has exactly as many cells as the header. Numbers are
//    parsed exactly (std::from_chars, round to nearest); a leading '+' is
//    accepted. Quoted cells are not supported.
//  - Without a `record` column the file is one record named `source_name`.
//    With one, the file splits into records in order of first appearance,
//    named "<source_name>#<record id>"; the rows of one record must be
//    contiguous.
//  - Line endings "\n" or "\r\n". Blank lines at the end are ignored; a blank
//    line followed by more rows is an error.
//
// Every parse error is INVALID_ARGUMENT with a message that starts with
// "file '<source_name>', line <n>" (1-based) and names the column where one
// is involved ("file 'a.csv', line 7, column 'bias_hz': cell 'x' is not a
// number"): empty input or no header, a missing required column, a known
// column given twice, a ragged row, an empty or non-numeric cell, a value out
// of double range, NaN/Inf, t_s not strictly increasing inside a record, an
// empty record id, a record id reappearing after another record, no data
// rows, or a record with fewer than `min_rows` rows (the line is that
// record's last row). Records returned satisfy ValidateRecord(r, min_rows).
struct CsvReadOptions {
  std::size_t min_rows = 3;  // per record; values below 1 act as 1
};

absl::StatusOr<std::vector<Record>> ParseCsv(std::string_view text, const std::string& source_name,
                                             const CsvReadOptions& options = {});
// Reads the whole stream, then ParseCsv(). FAILED_PRECONDITION when the
// stream is already failed (e.g. an ifstream that did not open); DATA_LOSS
// when it goes bad while reading.
absl::StatusOr<std::vector<Record>> ReadCsv(std::istream& in, const std::string& source_name,
                                            const CsvReadOptions& options = {});
// `path` is the source name. NOT_FOUND when the file does not exist; other
// open/read failures map errno (e.g. PERMISSION_DENIED).
absl::StatusOr<std::vector<Record>> ReadCsvFile(const std::string& path,
                                                const CsvReadOptions& options = {});

// Extra output columns (e.g. compensated_bias_hz), each the record's length.
struct CsvExtraColumn {
  std::string name;
  const std::vector<double>* values;
};

// Writes the header t_s,bias_hz,intensity_v[,temperature_c][,current_ma]
// [,extras...] (optional channels only when present) and one row per sample,
// "\n" line endings. Numbers are the shortest text that reads back as the
// identical double (at most 17 significant digits, like %.17g), so
// WriteCsv -> ReadCsv is bit-exact.
// REQUIRES: every extra has non-null values of record.size() entries.
void WriteCsv(std::ostream& out, const Record& record,
              const std::vector<CsvExtraColumn>& extras = {});
// INVALID_ARGUMENT when the record fails ValidateRecord(record, 0) or an
// extra column is null, has the wrong length or holds a non-finite value
// (such a file could not be read back); nothing is written then. Otherwise
// the errno-derived status when the file cannot be created or written.
absl::Status WriteCsvFile(const std::string& path, const Record& record,
                          const std::vector<CsvExtraColumn>& extras = {});

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_CSV_H_
