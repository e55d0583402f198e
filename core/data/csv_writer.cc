// CSV writing half of core/data/csv.h.

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/data/csv.h"
#include "core/data/format_double.h"
#include "core/data/record.h"

namespace gyrocomp {
namespace {

// Formats the CSV text in chunks of about kChunkBytes and hands each chunk
// to `sink`; returns false as soon as the sink does.
constexpr std::size_t kChunkBytes = 1 << 16;

bool FormatCsv(const Record& record, const std::vector<CsvExtraColumn>& extras,
               const std::function<bool(std::string_view)>& sink) {
  std::vector<const std::vector<double>*> columns = {&record.t_s, &record.bias_hz,
                                                     &record.intensity_v};
  std::string text = "t_s,bias_hz,intensity_v";
  if (!record.temperature_c.empty()) {
    columns.push_back(&record.temperature_c);
    text += ",temperature_c";
  }
  if (!record.current_ma.empty()) {
    columns.push_back(&record.current_ma);
    text += ",current_ma";
  }
  for (const CsvExtraColumn& extra : extras) {
    columns.push_back(extra.values);
    absl::StrAppend(&text, ",", extra.name);
  }
  text += '\n';
  for (std::size_t i = 0; i < record.size(); ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) text += ',';
      AppendDouble((*columns[c])[i], &text);
    }
    text += '\n';
    if (text.size() >= kChunkBytes) {
      if (!sink(text)) return false;
      text.clear();
    }
  }
  return sink(text);
}

absl::Status CheckWritable(const Record& record, const std::vector<CsvExtraColumn>& extras) {
  if (absl::Status s = ValidateRecord(record, 0); !s.ok()) return s;
  for (const CsvExtraColumn& extra : extras) {
    if (extra.values == nullptr) {
      return absl::InvalidArgumentError(absl::StrCat("record '", record.name, "': extra column '",
                                                     extra.name, "' has no values"));
    }
    if (extra.values->size() != record.size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "record '", record.name, "': extra column '", extra.name, "' has ", extra.values->size(),
          " values but the record has ", record.size(), " samples"));
    }
    for (std::size_t i = 0; i < extra.values->size(); ++i) {
      if (!std::isfinite((*extra.values)[i])) {
        return absl::InvalidArgumentError(absl::StrCat("record '", record.name, "', sample ", i,
                                                       ": ", extra.name, " is not finite"));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace

void WriteCsv(std::ostream& out, const Record& record, const std::vector<CsvExtraColumn>& extras) {
  FormatCsv(record, extras, [&out](std::string_view chunk) {
    out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    return static_cast<bool>(out);
  });
}

absl::Status WriteCsvFile(const std::string& path, const Record& record,
                          const std::vector<CsvExtraColumn>& extras) {
  if (absl::Status s = CheckWritable(record, extras); !s.ok()) return s;
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  errno = 0;
  std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "wb"));
  if (file == nullptr) {
    return absl::ErrnoToStatus(errno, absl::StrCat("cannot create file '", path, "'"));
  }
  const bool written = FormatCsv(record, extras, [&file](std::string_view chunk) {
    return std::fwrite(chunk.data(), 1, chunk.size(), file.get()) == chunk.size();
  });
  if (!written) {
    return absl::ErrnoToStatus(errno, absl::StrCat("cannot write file '", path, "'"));
  }
  if (std::fclose(file.release()) != 0) {
    return absl::ErrnoToStatus(errno, absl::StrCat("cannot write file '", path, "'"));
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp
