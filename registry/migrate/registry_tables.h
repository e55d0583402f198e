#ifndef GYROCOMP_REGISTRY_MIGRATE_REGISTRY_TABLES_H_
#define GYROCOMP_REGISTRY_MIGRATE_REGISTRY_TABLES_H_

// The registry's tables as the migration copies them (the same on both
// backends): columns with their kind, in foreign-key order, each read in
// primary-key order so both sides list rows alike.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/status.h"

namespace gyrocomp::registry_migrate {

enum class Kind { kInt, kOptionalInt, kDouble, kText, kBytes };

struct Column {
  const char* name;
  Kind kind;
};

struct Table {
  const char* name;
  std::vector<Column> columns;
  const char* order_by;
};

// gyros, model_versions, aliases, alias_history, scale_factor_history,
// drift_alarms, shadow_comparisons, shadow_comparison_allan.
const std::vector<Table>& Tables();

// "a, b, c"
std::string ColumnList(const Table& t);
// SELECT every column in primary-key order.
std::string SelectSql(const Table& t);

// INSERT of one row of every column, the value of column `index` written as
// placeholder(index, its kind) ("?" for SQLite, "$1::text" for PostgreSQL).
// kDouble is a double precision (REAL) column, copied bit for bit.
std::string InsertSql(const Table& t,
                      const std::function<std::string(std::size_t index, Kind kind)>& placeholder);

// OK when the target registry holds no gyros; FAILED_PRECONDITION naming
// how many it holds otherwise (a migration writes only into an empty one).
absl::Status CheckTargetEmpty(std::int64_t gyros);

}  // namespace gyrocomp::registry_migrate

#endif  // GYROCOMP_REGISTRY_MIGRATE_REGISTRY_TABLES_H_
