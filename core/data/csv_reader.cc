// CSV parsing half of core/data/csv.h.

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <istream>
#include <iterator>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_set>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "core/data/csv.h"
#include "core/data/format_double.h"
#include "core/data/record.h"

namespace gyrocomp {
namespace {

// The columns the reader understands; kNone marks an ignored column.
enum class Field { kNone, kTime, kBias, kIntensity, kTemperature, kCurrent, kRecord };

struct KnownColumn {
  absl::string_view name;
  Field field;
  bool required;
};
constexpr KnownColumn kKnownColumns[] = {
    {"t_s", Field::kTime, true},
    {"bias_hz", Field::kBias, true},
    {"intensity_v", Field::kIntensity, true},
    {"temperature_c", Field::kTemperature, false},
    {"current_ma", Field::kCurrent, false},
    {"record", Field::kRecord, false},
};

absl::string_view Trim(absl::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) {
    s.remove_suffix(1);
  }
  return s;
}

// Splits `line` at commas into `cells` (trimmed). Reuses the vector.
void SplitCells(absl::string_view line, std::vector<absl::string_view>* cells) {
  cells->clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == absl::string_view::npos) {
      cells->push_back(Trim(line.substr(start)));
      return;
    }
    cells->push_back(Trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

// Walks the text line by line; line numbers are 1-based.
class LineCursor {
 public:
  explicit LineCursor(absl::string_view text) : rest_(text), done_(text.empty()) {}

  // False at the end of the text. The returned line has no "\n" or "\r\n".
  bool Next(absl::string_view* line) {
    if (done_) return false;
    const std::size_t newline = rest_.find('\n');
    if (newline == absl::string_view::npos) {
      *line = rest_;
      done_ = true;
    } else {
      *line = rest_.substr(0, newline);
      rest_.remove_prefix(newline + 1);
      if (rest_.empty()) done_ = true;  // text ends with a line terminator
    }
    if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
    ++line_number_;
    return true;
  }
  std::size_t line_number() const { return line_number_; }

 private:
  absl::string_view rest_;
  bool done_;
  std::size_t line_number_ = 0;
};

class CsvParser {
 public:
  CsvParser(absl::string_view text, const std::string& source_name, const CsvReadOptions& options)
      : cursor_(text),
        source_(source_name),
        min_rows_(options.min_rows < 1 ? 1 : options.min_rows) {}

  absl::StatusOr<std::vector<Record>> Parse() {
    if (absl::Status s = ParseHeader(); !s.ok()) return s;
    absl::string_view line;
    std::size_t blank_line = 0;  // first blank line seen, 0 if none
    while (cursor_.Next(&line)) {
      if (Trim(line).empty()) {
        if (blank_line == 0) blank_line = cursor_.line_number();
        continue;
      }
      if (blank_line != 0) {
        return Error(blank_line, absl::StrCat("blank line inside the data "
                                              "(more rows follow on line ",
                                              cursor_.line_number(), ")"));
      }
      if (absl::Status s = ParseRow(line); !s.ok()) return s;
    }
    if (records_.empty()) return Error(1, "no data rows after the header");
    for (std::size_t r = 0; r < records_.size(); ++r) {
      if (records_[r].size() < min_rows_) {
        return Error(last_line_[r],
                     absl::StrCat("record '", records_[r].name, "' has ", records_[r].size(),
                                  " rows, at least ", min_rows_, " required"));
      }
    }
    return std::move(records_);
  }

 private:
  absl::Status Error(std::size_t line, absl::string_view what) const {
    return absl::InvalidArgumentError(
        absl::StrCat("file '", source_, "', line ", line, ": ", what));
  }
  absl::Status CellError(std::size_t column, absl::string_view what) const {
    return absl::InvalidArgumentError(absl::StrCat("file '", source_, "', line ",
                                                   cursor_.line_number(), ", column '",
                                                   header_[column], "': ", what));
  }

  absl::Status ParseHeader() {
    absl::string_view line;
    if (!cursor_.Next(&line)) return Error(1, "empty file, no header row");
    constexpr absl::string_view kByteOrderMark = "\xEF\xBB\xBF";
    if (line.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
      line.remove_prefix(kByteOrderMark.size());
    }
    if (Trim(line).empty()) return Error(1, "empty header row");
    std::vector<absl::string_view> cells;
    SplitCells(line, &cells);
    header_.clear();
    for (absl::string_view cell : cells) header_.emplace_back(cell);
    fields_.assign(cells.size(), Field::kNone);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      for (const KnownColumn& known : kKnownColumns) {
        if (cells[c] != known.name) continue;
        if (ColumnOf(known.field) >= 0) {
          return Error(1, absl::StrCat("column '", known.name, "' appears more than once"));
        }
        fields_[c] = known.field;
      }
    }
    for (const KnownColumn& known : kKnownColumns) {
      if (known.required && ColumnOf(known.field) < 0) {
        return Error(1, absl::StrCat("missing required column '", known.name, "'"));
      }
    }
    record_column_ = ColumnOf(Field::kRecord);
    return absl::OkStatus();
  }

  int ColumnOf(Field field) const {
    for (std::size_t c = 0; c < fields_.size(); ++c) {
      if (fields_[c] == field) return static_cast<int>(c);
    }
    return -1;
  }

  absl::Status ParseRow(absl::string_view line) {
    SplitCells(line, &cells_);
    if (cells_.size() != header_.size()) {
      std::string what =
          absl::StrCat(cells_.size(), " cells but the header has ", header_.size(), " columns");
      if (cells_.size() < header_.size()) {
        absl::StrAppend(&what, "; column '", header_[cells_.size()], "' is missing");
      } else {
        absl::StrAppend(&what, "; extra cell after column '", header_.back(), "'");
      }
      return Error(cursor_.line_number(), what);
    }
    Record* record = nullptr;
    if (absl::Status s = SelectRecord(&record); !s.ok()) return s;
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      std::vector<double>* column = nullptr;
      switch (fields_[c]) {
        case Field::kTime:
          column = &record->t_s;
          break;
        case Field::kBias:
          column = &record->bias_hz;
          break;
        case Field::kIntensity:
          column = &record->intensity_v;
          break;
        case Field::kTemperature:
          column = &record->temperature_c;
          break;
        case Field::kCurrent:
          column = &record->current_ma;
          break;
        case Field::kNone:
        case Field::kRecord:
          continue;
      }
      double value = 0.0;
      if (absl::Status s = ParseNumber(c, &value); !s.ok()) return s;
      if (fields_[c] == Field::kTime && !record->t_s.empty() && !(value > record->t_s.back())) {
        return CellError(
            c,
            absl::StrCat(FormatDouble(value), " is not greater than the previous row's ",
                         FormatDouble(record->t_s.back()), " (t_s must increase inside a record)"));
      }
      column->push_back(value);
    }
    last_line_.back() = cursor_.line_number();
    return absl::OkStatus();
  }

  // Points *record at the record this row belongs to, starting a new one
  // when the record id changes.
  absl::Status SelectRecord(Record** record) {
    if (record_column_ < 0) {
      if (records_.empty()) StartRecord(source_);
      *record = &records_.back();
      return absl::OkStatus();
    }
    const auto column = static_cast<std::size_t>(record_column_);
    const absl::string_view id = cells_[column];
    if (id.empty()) return CellError(column, "empty record id");
    if (records_.empty() || id != current_id_) {
      if (!seen_ids_.emplace(id).second) {
        return CellError(column,
                         absl::StrCat("record '", id, "' reappears after record '", current_id_,
                                      "'; the rows of a record must be "
                                      "contiguous"));
      }
      current_id_ = std::string(id);
      StartRecord(absl::StrCat(source_, "#", id));
    }
    *record = &records_.back();
    return absl::OkStatus();
  }

  void StartRecord(std::string name) {
    records_.emplace_back();
    records_.back().name = std::move(name);
    last_line_.push_back(0);
  }

  absl::Status ParseNumber(std::size_t column, double* value) const {
    absl::string_view cell = cells_[column];
    if (cell.empty()) return CellError(column, "empty cell");
    absl::string_view digits = cell;
    // from_chars rejects a leading '+'; accept exactly one before a digit or
    // '.'.
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') {
      digits.remove_prefix(1);
    }
    const char* end = digits.data() + digits.size();
    const std::from_chars_result result = std::from_chars(digits.data(), end, *value);
    if (result.ec == std::errc::result_out_of_range && result.ptr == end) {
      return CellError(column, absl::StrCat("'", cell, "' is outside the double range"));
    }
    if (result.ec != std::errc() || result.ptr != end) {
      return CellError(column, absl::StrCat("cell '", cell, "' is not a number"));
    }
    if (std::isnan(*value)) return CellError(column, "value is NaN");
    if (std::isinf(*value)) {
      return CellError(column, absl::StrCat("value is ", *value > 0 ? "+Inf" : "-Inf"));
    }
    return absl::OkStatus();
  }

  LineCursor cursor_;
  const std::string& source_;
  const std::size_t min_rows_;
  std::vector<std::string> header_;
  std::vector<Field> fields_;
  int record_column_ = -1;  // -1: no record column, one record per file

  std::vector<absl::string_view> cells_;  // current row, reused
  std::vector<Record> records_;
  std::vector<std::size_t> last_line_;  // per record, its last row's line
  std::string current_id_;
  std::unordered_set<std::string> seen_ids_;
};

}  // namespace

absl::StatusOr<std::vector<Record>> ParseCsv(std::string_view text, const std::string& source_name,
                                             const CsvReadOptions& options) {
  return CsvParser(absl::string_view(text.data(), text.size()), source_name, options).Parse();
}

absl::StatusOr<std::vector<Record>> ReadCsv(std::istream& in, const std::string& source_name,
                                            const CsvReadOptions& options) {
  if (!in) {
    return absl::FailedPreconditionError(
        absl::StrCat("file '", source_name, "': stream is not readable (not opened?)"));
  }
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof(chunk)) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {
    return absl::DataLossError(absl::StrCat("file '", source_name, "': read failed"));
  }
  return ParseCsv(text, source_name, options);
}

absl::StatusOr<std::vector<Record>> ReadCsvFile(const std::string& path,
                                                const CsvReadOptions& options) {
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  errno = 0;
  std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "rb"));
  if (file == nullptr) {
    return absl::ErrnoToStatus(errno, absl::StrCat("cannot open file '", path, "'"));
  }
  std::string text;
  char chunk[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof(chunk), file.get())) > 0) {
    text.append(chunk, got);
  }
  if (std::ferror(file.get())) {
    return absl::ErrnoToStatus(errno, absl::StrCat("cannot read file '", path, "'"));
  }
  return ParseCsv(text, path, options);
}

}  // namespace gyrocomp
