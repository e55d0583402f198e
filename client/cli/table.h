#ifndef GYROCOMP_CLIENT_CLI_TABLE_H_
#define GYROCOMP_CLIENT_CLI_TABLE_H_

#include <ostream>
#include <string>
#include <vector>

namespace gyrocomp::cli {

// A plain-text table for people: a header row, aligned columns, numbers
// right-aligned.
class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void AddRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void Print(std::ostream& out) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// "%.*g"-style formatting helpers for table cells.
std::string Fixed(double v, int digits);
std::string Sci(double v, int digits = 3);
std::string Percent(double ratio);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_TABLE_H_
