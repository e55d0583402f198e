// SqliteRegistry's shadow comparisons: AddShadowComparison,
// ListShadowComparisons (registry/shadow_comparison_rows.h).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "registry/shadow_comparison_rows.h"
#include "registry/sqlite_registry_impl.h"
#include "registry/sqlite_statements.h"

namespace gyrocomp::registry_internal {
namespace {

// A statement's row as shadow_comparison_rows.h reads it.
struct Row {
  SQLite::Statement& statement;
  std::int64_t Int64(int i) const { return statement.getColumn(i).getInt64(); }
  double Double(int i) const { return statement.getColumn(i).getDouble(); }
};

}  // namespace

absl::Status SqliteRegistry::AddShadowComparison(const ShadowComparison& delta) {
  if (absl::Status s = ValidateShadowComparison(delta); !s.ok()) return s;
  return Write("add shadow comparison", [&](Connection& c) -> absl::Status {
    if (absl::Status s = GyroExists(c, delta.serial); !s.ok()) return s;
    const ComparisonSums& d = delta.sums;
    {
      ScopedStatement q(c.statements().upsert_shadow_comparison);
      q->bind(1, delta.serial);
      q->bind(2, delta.primary_version);
      q->bind(3, delta.shadow_version);
      q->bind(4, delta.sample_period_s);
      q->bind(5, d.samples);
      q->bind(6, d.primary.sum);
      q->bind(7, d.primary.sum_sq);
      q->bind(8, d.primary.flagged);
      q->bind(9, d.shadow.sum);
      q->bind(10, d.shadow.sum_sq);
      q->bind(11, d.shadow.flagged);
      q->bind(12, absl::ToUnixMicros(absl::Now()));
      q->exec();
    }
    for (int k = 0; k < kAllanOctaves; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (d.primary.allan.num_diffs[i] == 0) continue;
      ScopedStatement q(c.statements().upsert_shadow_allan);
      q->bind(1, delta.serial);
      q->bind(2, delta.primary_version);
      q->bind(3, delta.shadow_version);
      q->bind(4, k);
      q->bind(5, d.primary.allan.num_diffs[i]);
      q->bind(6, d.primary.allan.sum_sq_diff[i]);
      q->bind(7, d.shadow.allan.sum_sq_diff[i]);
      q->exec();
    }
    return absl::OkStatus();
  });
}

absl::StatusOr<std::vector<ShadowComparison>> SqliteRegistry::ListShadowComparisons(
    const std::string& serial) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  return Read("list shadow comparisons",
              [&](Connection& c) -> absl::StatusOr<std::vector<ShadowComparison>> {
                if (absl::Status s = GyroExists(c, serial); !s.ok()) return s;
                std::vector<ShadowComparison> list;
                {
                  ScopedStatement q(c.statements().select_shadow_comparisons);
                  q->bind(1, serial);
                  while (q->executeStep()) list.push_back(DecodeShadowComparison(Row{*q}, serial));
                }
                ScopedStatement q(c.statements().select_shadow_allan);
                q->bind(1, serial);
                while (q->executeStep()) AddAllanRow(Row{*q}, &list);
                return list;
              });
}

}  // namespace gyrocomp::registry_internal
