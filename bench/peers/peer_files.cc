#include "bench/peers/peer_files.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace gyrocomp::bench {
namespace {

// Reads the data lines of a CSV file with `columns` numeric columns.
absl::StatusOr<std::vector<std::vector<double>>> ReadNumericCsv(const std::string& path,
                                                                std::size_t columns) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  std::vector<std::vector<double>> rows;
  std::string line;
  std::getline(in, line);  // header
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    std::vector<std::string> fields = absl::StrSplit(line, ',');
    if (fields.size() != columns) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, " line ", line_no, ": ", fields.size(), " fields, want ", columns));
    }
    std::vector<double> row(columns);
    for (std::size_t k = 0; k < columns; ++k) {
      if (!absl::SimpleAtod(fields[k], &row[k])) {
        return absl::InvalidArgumentError(
            absl::StrCat(path, " line ", line_no, ": field ", k + 1, " is not a number"));
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

absl::Status WriteLines(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) return absl::InternalError(absl::StrCat(path, ": cannot write"));
  return absl::OkStatus();
}

std::string Exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

absl::Status WriteTrainCsv(const std::string& path, const Dataset& data) {
  std::string text = "x0,x1,x2,y\n";
  for (Eigen::Index i = 0; i < data.num_samples(); ++i) {
    absl::StrAppend(&text, Exact(data.x(0, i)), ",", Exact(data.x(1, i)), ",", Exact(data.x(2, i)),
                    ",", Exact(data.y[i]), "\n");
  }
  return WriteLines(path, text);
}

absl::Status WriteInitCsv(const std::string& path, const std::vector<InitialParams>& inits) {
  std::string text = "seed";
  for (int p = 0; p < 26; ++p) absl::StrAppend(&text, ",p", p);
  text += "\n";
  for (const InitialParams& init : inits) {
    absl::StrAppend(&text, init.seed);
    for (double v : init.params) absl::StrAppend(&text, ",", Exact(v));
    text += "\n";
  }
  return WriteLines(path, text);
}

absl::StatusOr<Dataset> ReadTrainCsv(const std::string& path) {
  absl::StatusOr<std::vector<std::vector<double>>> rows = ReadNumericCsv(path, 4);
  if (!rows.ok()) return rows.status();
  const auto n = static_cast<Eigen::Index>(rows->size());
  Eigen::MatrixXd x(3, n);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::vector<double>& r = (*rows)[static_cast<std::size_t>(i)];
    x.col(i) << r[0], r[1], r[2];
    y[i] = r[3];
  }
  return Dataset::Create(std::move(x), std::move(y));
}

absl::StatusOr<std::vector<InitialParams>> ReadInitCsv(const std::string& path) {
  absl::StatusOr<std::vector<std::vector<double>>> rows = ReadNumericCsv(path, 27);
  if (!rows.ok()) return rows.status();
  std::vector<InitialParams> inits;
  for (const std::vector<double>& r : *rows) {
    InitialParams init;
    init.seed = static_cast<std::uint64_t>(r[0]);
    init.params = Eigen::Map<const Eigen::VectorXd>(r.data() + 1, 26);
    inits.push_back(std::move(init));
  }
  return inits;
}

}  // namespace gyrocomp::bench
