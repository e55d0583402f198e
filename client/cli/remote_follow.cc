#include "client/cli/remote_follow.h"

#include <charconv>
#include <cmath>
#include <filesystem>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace gyrocomp::cli {
namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  for (absl::string_view cell : absl::StrSplit(line, ',')) {
    cells.emplace_back(absl::StripAsciiWhitespace(cell));
  }
  return cells;
}

bool ParseNumber(const std::string& cell, double* value) {
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, *value);
  return ec == std::errc() && ptr == end && begin != end;
}

}  // namespace

absl::StatusOr<std::unique_ptr<CsvFollower>> CsvFollower::Open(const std::string& path) {
  std::unique_ptr<CsvFollower> f(new CsvFollower(path));
  f->in_.open(path, std::ios::binary);
  if (!f->in_) return absl::NotFoundError(absl::StrCat("cannot open '", path, "'"));
  return f;
}

absl::Status CsvFollower::Error(const std::string& column, const std::string& what) const {
  std::string where = absl::StrCat("file '", path_, "', line ", line_);
  if (!column.empty()) absl::StrAppend(&where, ", column '", column, "'");
  return absl::InvalidArgumentError(absl::StrCat(where, ": ", what));
}

absl::Status CsvFollower::ParseHeader(const std::string& raw) {
  std::string line = raw;
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte order mark
  std::vector<std::string> cells = SplitCells(line);
  for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
    int* slot = nullptr;
    if (cells[c] == "t_s") slot = &col_t_;
    if (cells[c] == "bias_hz") slot = &col_bias_;
    if (cells[c] == "intensity_v") slot = &col_intensity_;
    if (cells[c] == "temperature_c") slot = &col_temperature_;
    if (cells[c] == "current_ma") slot = &col_current_;
    if (cells[c] == "record") slot = &col_record_;
    if (slot == nullptr) continue;
    if (*slot >= 0) return Error(cells[c], "column given twice");
    *slot = c;
  }
  for (const auto& [col, name] : {std::pair{col_t_, "t_s"}, std::pair{col_bias_, "bias_hz"},
                                  std::pair{col_intensity_, "intensity_v"}}) {
    if (col < 0) return Error("", absl::StrCat("missing required column '", name, "'"));
  }
  columns_ = std::move(cells);
  return absl::OkStatus();
}

absl::Status CsvFollower::ParseRow(const std::string& line, std::vector<SampleBatch>* out) {
  const std::vector<std::string> cells = SplitCells(line);
  if (cells.size() != columns_.size()) {
    return Error("",
                 absl::StrCat("row has ", cells.size(), " cells, the header ", columns_.size()));
  }
  auto number = [&](int col, double* v) -> absl::Status {
    if (cells[col].empty()) return Error(columns_[col], "empty cell");
    if (!ParseNumber(cells[col], v)) {
      return Error(columns_[col], absl::StrCat("cell '", cells[col], "' is not a number"));
    }
    if (!std::isfinite(*v)) return Error(columns_[col], "value is not finite");
    return absl::OkStatus();
  };
  double t = 0, b = 0, i = 0, temp = 0, cur = 0;
  for (const auto& [col, v] :
       {std::pair{col_t_, &t}, std::pair{col_bias_, &b}, std::pair{col_intensity_, &i},
        std::pair{col_temperature_, &temp}, std::pair{col_current_, &cur}}) {
    if (col < 0) continue;
    absl::Status s = number(col, v);
    if (!s.ok()) return s;
  }
  const std::string id = col_record_ >= 0 ? cells[col_record_] : std::string();
  if (col_record_ >= 0 && id.empty()) return Error("record", "empty record id");
  const bool starts = record_index_ < 0 || id != record_id_;
  if (!starts && !(t > last_t_s_)) {
    return Error("t_s", absl::StrCat("t_s ", cells[col_t_], " does not increase"));
  }
  if (starts) {
    ++record_index_;
    record_id_ = id;
  }
  if (out->empty() || starts) {
    SampleBatch batch;
    batch.record_index = static_cast<std::uint32_t>(record_index_);
    batch.record_name = col_record_ >= 0 ? id : std::filesystem::path(path_).filename().string();
    out->push_back(std::move(batch));
  }
  SampleBatch& batch = out->back();
  batch.t_s.push_back(t);
  batch.bias_hz.push_back(b);
  batch.intensity_v.push_back(i);
  if (col_temperature_ >= 0) batch.temperature_c.push_back(temp);
  if (col_current_ >= 0) batch.current_ma.push_back(cur);
  last_t_s_ = t;
  ++rows_read_;
  return absl::OkStatus();
}

absl::StatusOr<std::vector<SampleBatch>> CsvFollower::Poll() {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path_, ec);
  if (ec) return absl::NotFoundError(absl::StrCat("cannot read '", path_, "': ", ec.message()));
  if (size < offset_ + pending_.size()) {
    return absl::DataLossError(absl::StrCat("file '", path_, "' shrank from ",
                                            offset_ + pending_.size(), " to ", size,
                                            " bytes while following it"));
  }
  std::vector<SampleBatch> out;
  in_.clear();  // clear EOF from the previous poll
  in_.seekg(static_cast<std::streamoff>(offset_ + pending_.size()));
  std::string chunk(size - offset_ - pending_.size(), '\0');
  in_.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
  chunk.resize(static_cast<std::size_t>(in_.gcount()));
  pending_ += chunk;
  std::size_t start = 0;
  for (std::size_t nl = pending_.find('\n'); nl != std::string::npos;
       nl = pending_.find('\n', start)) {
    std::string line = pending_.substr(start, nl - start);
    offset_ += nl + 1 - start;
    start = nl + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++line_;
    if (line.empty()) continue;  // a blank line: the bench may be between rows
    absl::Status s = header_seen() ? ParseRow(line, &out) : ParseHeader(line);
    if (!s.ok()) return s;
  }
  pending_.erase(0, start);
  return out;
}

}  // namespace gyrocomp::cli
