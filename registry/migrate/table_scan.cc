#include "registry/migrate/table_scan.h"

#include <string>

#include "absl/strings/str_cat.h"

namespace gyrocomp::registry_migrate {

using registry_internal::PgConnection;
using registry_internal::PgParams;
using registry_internal::PgResult;

absl::Status ScanPgTable(PgConnection& c, const Table& t, absl::string_view what,
                         const std::function<absl::Status(const PgResult&, int)>& row) {
  const std::string declare = absl::StrCat("DECLARE scan NO SCROLL CURSOR FOR ", SelectSql(t));
  if (absl::StatusOr<PgResult> r = c.Exec(declare.c_str(), what); !r.ok()) return r.status();
  for (;;) {
    absl::StatusOr<PgResult> batch = c.RunSql("FETCH 64 FROM scan", PgParams(), what);
    if (!batch.ok()) return batch.status();
    if (batch->rows() == 0) break;
    for (int i = 0; i < batch->rows(); ++i) {
      if (absl::Status s = row(*batch, i); !s.ok()) return s;
    }
  }
  absl::StatusOr<PgResult> closed = c.Exec("CLOSE scan", what);
  return closed.status();
}

void HashPgRow(const PgResult& r, int i, const Table& t, TableChecksum* sum) {
  for (int col = 0; col < static_cast<int>(t.columns.size()); ++col) {
    switch (t.columns[col].kind) {
      case Kind::kInt:
      case Kind::kOptionalInt:
        sum->AddOptionalInt(r.OptionalInt64(i, col));
        break;
      case Kind::kDouble:
        sum->AddDouble(r.Double(i, col));
        break;
      case Kind::kText:
      case Kind::kBytes:
        sum->AddBytes(r.Bytes(i, col));
        break;
    }
  }
  sum->EndRow();
}

std::string SqliteBytes(const SQLite::Column& column) {
  const void* data = column.getBlob();
  const int size = column.getBytes();
  if (data == nullptr || size <= 0) return std::string();
  return std::string(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

void HashSqliteRow(SQLite::Statement& q, const Table& t, TableChecksum* sum) {
  for (int col = 0; col < static_cast<int>(t.columns.size()); ++col) {
    const SQLite::Column value = q.getColumn(col);
    switch (t.columns[col].kind) {
      case Kind::kInt:
      case Kind::kOptionalInt:
        if (value.isNull()) {
          sum->AddNull();
        } else {
          sum->AddInt(value.getInt64());
        }
        break;
      case Kind::kDouble:
        sum->AddDouble(value.getDouble());
        break;
      case Kind::kText:
      case Kind::kBytes:
        sum->AddBytes(SqliteBytes(value));
        break;
    }
  }
  sum->EndRow();
}

}  // namespace gyrocomp::registry_migrate
