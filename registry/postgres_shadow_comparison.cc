// PostgresRegistry's shadow comparisons: AddShadowComparison,
// ListShadowComparisons (registry/shadow_comparison_rows.h).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "registry/postgres_registry_impl.h"
#include "registry/postgres_statements.h"
#include "registry/shadow_comparison_rows.h"

namespace gyrocomp::registry_internal {
namespace {

// One result row as shadow_comparison_rows.h reads it.
struct Row {
  const PgResult& result;
  int row;
  std::int64_t Int64(int i) const { return result.Int64(row, i); }
  double Double(int i) const { return result.Double(row, i); }
};

}  // namespace

absl::Status PostgresRegistry::AddShadowComparison(const ShadowComparison& delta) {
  if (absl::Status s = ValidateShadowComparison(delta); !s.ok()) return s;
  constexpr absl::string_view kWhat = "add shadow comparison";
  std::vector<RegistryChange> made;  // nothing a cache depends on
  return Write(kWhat, &made, [&](PgConnection& c) -> absl::Status {
    if (absl::Status s = PgGyroExists(c, delta.serial, kWhat); !s.ok()) return s;
    const ComparisonSums& d = delta.sums;
    absl::StatusOr<PgResult> totals = c.Run(pg::kUpsertShadowComparison,
                                            PgParams()
                                                .Bytes(delta.serial)
                                                .Int64(delta.primary_version)
                                                .Int64(delta.shadow_version)
                                                .Double(delta.sample_period_s)
                                                .Int64(d.samples)
                                                .Double(d.primary.sum)
                                                .Double(d.primary.sum_sq)
                                                .Int64(d.primary.flagged)
                                                .Double(d.shadow.sum)
                                                .Double(d.shadow.sum_sq)
                                                .Int64(d.shadow.flagged)
                                                .Int64(absl::ToUnixMicros(absl::Now())),
                                            kWhat);
    if (!totals.ok()) return totals.status();
    for (int k = 0; k < kAllanOctaves; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (d.primary.allan.num_diffs[i] == 0) continue;
      absl::StatusOr<PgResult> allan = c.Run(pg::kUpsertShadowAllan,
                                             PgParams()
                                                 .Bytes(delta.serial)
                                                 .Int64(delta.primary_version)
                                                 .Int64(delta.shadow_version)
                                                 .Int64(k)
                                                 .Int64(d.primary.allan.num_diffs[i])
                                                 .Double(d.primary.allan.sum_sq_diff[i])
                                                 .Double(d.shadow.allan.sum_sq_diff[i]),
                                             kWhat);
      if (!allan.ok()) return allan.status();
    }
    return absl::OkStatus();
  });
}

absl::StatusOr<std::vector<ShadowComparison>> PostgresRegistry::ListShadowComparisons(
    const std::string& serial) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  constexpr absl::string_view kWhat = "list shadow comparisons";
  return Read(kWhat, [&](PgConnection& c) -> absl::StatusOr<std::vector<ShadowComparison>> {
    // The totals and the Allan rows from one snapshot: a replica's addition
    // in between would otherwise show in one and not the other.
    absl::StatusOr<PgTransaction> snapshot = PgTransaction::BeginSnapshot(c, kWhat);
    if (!snapshot.ok()) return snapshot.status();
    if (absl::Status s = PgGyroExists(c, serial, kWhat); !s.ok()) return s;
    absl::StatusOr<PgResult> totals =
        c.Run(pg::kSelectShadowComparisons, PgParams().Bytes(serial), kWhat);
    if (!totals.ok()) return totals.status();
    absl::StatusOr<PgResult> allan = c.Run(pg::kSelectShadowAllan, PgParams().Bytes(serial), kWhat);
    if (!allan.ok()) return allan.status();
    std::vector<ShadowComparison> list;
    for (int r = 0; r < totals->rows(); ++r) {
      list.push_back(DecodeShadowComparison(Row{*totals, r}, serial));
    }
    for (int r = 0; r < allan->rows(); ++r) AddAllanRow(Row{*allan, r}, &list);
    return list;
  });
}

}  // namespace gyrocomp::registry_internal
