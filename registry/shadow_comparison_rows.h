#ifndef GYROCOMP_REGISTRY_SHADOW_COMPARISON_ROWS_H_
#define GYROCOMP_REGISTRY_SHADOW_COMPARISON_ROWS_H_

// Shadow comparisons in the registry's tables, for both backends: the SQL
// (placeholders $1, $2, ... in order, which SQLite reads as numbered
// parameters and PostgreSQL types from the columns), the argument checks and
// the row decoders. Internal to the registry library.
//
// Tables (schema version 3 of both backends):
//   shadow_comparisons      one row per (serial, primary_version,
//                           shadow_version): sample_period_s, samples, and
//                           per series sum, sum_sq, flagged; updated_at (us)
//   shadow_comparison_allan one row per (serial, primary_version,
//                           shadow_version, octave) with a difference:
//                           num_diffs and per series sum_sq_diff
// Every addition is an INSERT ... ON CONFLICT DO UPDATE SET x = x +
// excluded.x, so concurrent writers add and never overwrite.
//
// `Row` reads column i of one result row: Int64(i), Double(i).

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "absl/time/time.h"
#include "registry/model_registry.h"

namespace gyrocomp::registry_internal {

// ($1 serial, $2 primary_version, $3 shadow_version, $4 sample_period_s,
//  $5 samples, $6 primary_sum, $7 primary_sum_sq, $8 primary_flagged,
//  $9 shadow_sum, $10 shadow_sum_sq, $11 shadow_flagged, $12 updated_at)
inline constexpr char kUpsertShadowComparisonSql[] =
    "INSERT INTO shadow_comparisons (serial, primary_version, shadow_version, "
    "sample_period_s, samples, primary_sum, primary_sum_sq, primary_flagged, "
    "shadow_sum, shadow_sum_sq, shadow_flagged, updated_at) "
    "VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12) "
    "ON CONFLICT (serial, primary_version, shadow_version) DO UPDATE SET "
    "samples = shadow_comparisons.samples + excluded.samples, "
    "primary_sum = shadow_comparisons.primary_sum + excluded.primary_sum, "
    "primary_sum_sq = shadow_comparisons.primary_sum_sq + excluded.primary_sum_sq, "
    "primary_flagged = shadow_comparisons.primary_flagged + excluded.primary_flagged, "
    "shadow_sum = shadow_comparisons.shadow_sum + excluded.shadow_sum, "
    "shadow_sum_sq = shadow_comparisons.shadow_sum_sq + excluded.shadow_sum_sq, "
    "shadow_flagged = shadow_comparisons.shadow_flagged + excluded.shadow_flagged, "
    "updated_at = excluded.updated_at";
// ($1 serial, $2 primary_version, $3 shadow_version, $4 octave,
//  $5 num_diffs, $6 primary_sum_sq_diff, $7 shadow_sum_sq_diff)
inline constexpr char kUpsertShadowAllanSql[] =
    "INSERT INTO shadow_comparison_allan (serial, primary_version, shadow_version, "
    "octave, num_diffs, primary_sum_sq_diff, shadow_sum_sq_diff) "
    "VALUES ($1, $2, $3, $4, $5, $6, $7) "
    "ON CONFLICT (serial, primary_version, shadow_version, octave) DO UPDATE SET "
    "num_diffs = shadow_comparison_allan.num_diffs + excluded.num_diffs, "
    "primary_sum_sq_diff = shadow_comparison_allan.primary_sum_sq_diff + "
    "excluded.primary_sum_sq_diff, "
    "shadow_sum_sq_diff = shadow_comparison_allan.shadow_sum_sq_diff + "
    "excluded.shadow_sum_sq_diff";
// ($1 serial) -> the columns DecodeShadowComparison reads.
inline constexpr char kSelectShadowComparisonsSql[] =
    "SELECT primary_version, shadow_version, sample_period_s, samples, primary_sum, "
    "primary_sum_sq, primary_flagged, shadow_sum, shadow_sum_sq, shadow_flagged, updated_at "
    "FROM shadow_comparisons WHERE serial = $1 ORDER BY primary_version, shadow_version";
// ($1 serial) -> the columns AddAllanRow reads.
inline constexpr char kSelectShadowAllanSql[] =
    "SELECT primary_version, shadow_version, octave, num_diffs, primary_sum_sq_diff, "
    "shadow_sum_sq_diff FROM shadow_comparison_allan WHERE serial = $1";

// AddShadowComparison's argument checks (ModelRegistry).
absl::Status ValidateShadowComparison(const ShadowComparison& delta);

template <typename Row>
ShadowComparison DecodeShadowComparison(const Row& row, const std::string& serial) {
  ShadowComparison c;
  c.serial = serial;
  c.primary_version = row.Int64(0);
  c.shadow_version = row.Int64(1);
  c.sample_period_s = row.Double(2);
  c.sums.samples = row.Int64(3);
  c.sums.primary.sum = row.Double(4);
  c.sums.primary.sum_sq = row.Double(5);
  c.sums.primary.flagged = row.Int64(6);
  c.sums.shadow.sum = row.Double(7);
  c.sums.shadow.sum_sq = row.Double(8);
  c.sums.shadow.flagged = row.Int64(9);
  c.updated_at = absl::FromUnixMicros(row.Int64(10));
  return c;
}

// Puts one shadow_comparison_allan row into its comparison of `list`
// (rows of an octave outside 0 .. kAllanOctaves-1 or of no listed
// comparison are skipped: a later build may keep more octaves).
template <typename Row>
void AddAllanRow(const Row& row, std::vector<ShadowComparison>* list) {
  const std::int64_t octave = row.Int64(2);
  if (octave < 0 || octave >= kAllanOctaves) return;
  for (ShadowComparison& c : *list) {
    if (c.primary_version != row.Int64(0) || c.shadow_version != row.Int64(1)) continue;
    const auto k = static_cast<std::size_t>(octave);
    c.sums.primary.allan.num_diffs[k] = row.Int64(3);
    c.sums.shadow.allan.num_diffs[k] = row.Int64(3);
    c.sums.primary.allan.sum_sq_diff[k] = row.Double(4);
    c.sums.shadow.allan.sum_sq_diff[k] = row.Double(5);
    return;
  }
}

}  // namespace gyrocomp::registry_internal

#endif  // GYROCOMP_REGISTRY_SHADOW_COMPARISON_ROWS_H_
