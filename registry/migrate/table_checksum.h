#ifndef GYROCOMP_REGISTRY_MIGRATE_TABLE_CHECKSUM_H_
#define GYROCOMP_REGISTRY_MIGRATE_TABLE_CHECKSUM_H_

// A SHA-256 over the rows of one table in primary-key order, in an encoding
// both backends produce alike: per value a tag ('N' NULL, 'I' integer as
// decimal text, 'D' double as its 8 IEEE-754 bytes, little endian, 'B'
// bytes) followed by the byte length (8 bytes, little
// endian) and the bytes. Two stores hold the same rows exactly when the
// checksums (and row counts) agree.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace gyrocomp::registry_migrate {

class TableChecksum {
 public:
  TableChecksum();
  ~TableChecksum();
  TableChecksum(const TableChecksum&) = delete;
  TableChecksum& operator=(const TableChecksum&) = delete;

  void AddNull();
  void AddInt(std::int64_t value);
  void AddOptionalInt(std::optional<std::int64_t> value);
  void AddDouble(double value);
  void AddBytes(absl::string_view bytes);
  // Ends a row.
  void EndRow() { ++rows_; }

  std::int64_t rows() const { return rows_; }
  // Lower-case hex SHA-256 of everything added. Call once.
  std::string FinishHex();

 private:
  void Add(char tag, absl::string_view bytes);

  struct Digest;
  std::unique_ptr<Digest> digest_;
  std::int64_t rows_ = 0;
};

// One copied table: its row count and the SHA-256 of its rows
// (TableChecksum) as read from the source and as read
// back from the target.
struct TableCopy {
  std::string table;
  std::int64_t rows = 0;
  std::string source_sha256;
  std::string target_sha256;
};

// Ends the target side of a copy: sets copy->target_sha256 from `sum`
// (read back from the target), then DATA_LOSS naming the table, both row
// counts and both digests unless they equal the source's in *copy.
absl::Status FinishTargetChecksum(TableChecksum& sum, TableCopy* copy);

}  // namespace gyrocomp::registry_migrate

#endif  // GYROCOMP_REGISTRY_MIGRATE_TABLE_CHECKSUM_H_
