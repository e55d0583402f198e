#include "registry/shadow_comparison_rows.h"

#include <cmath>
#include <cstdint>

#include "absl/strings/str_cat.h"
#include "registry/request_checks.h"

namespace gyrocomp::registry_internal {
namespace {

bool AnyNegative(const SeriesSums& s) {
  if (s.flagged < 0) return true;
  for (std::int64_t n : s.allan.num_diffs) {
    if (n < 0) return true;
  }
  return false;
}

}  // namespace

absl::Status ValidateShadowComparison(const ShadowComparison& delta) {
  if (absl::Status s = ValidateSerial(delta.serial); !s.ok()) return s;
  if (absl::Status s = ValidateVersionNumber(delta.primary_version); !s.ok()) return s;
  if (absl::Status s = ValidateVersionNumber(delta.shadow_version); !s.ok()) return s;
  if (delta.primary_version == delta.shadow_version) {
    return absl::InvalidArgumentError(absl::StrCat(
        "shadow version ", delta.shadow_version, " is the primary version; compare two versions"));
  }
  if (!std::isfinite(delta.sample_period_s) || delta.sample_period_s <= 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("sample_period_s is ", delta.sample_period_s, ", must be finite and > 0"));
  }
  if (delta.sums.samples < 0 || AnyNegative(delta.sums.primary) || AnyNegative(delta.sums.shadow)) {
    return absl::InvalidArgumentError("a shadow comparison count is negative");
  }
  return absl::OkStatus();
}

}  // namespace gyrocomp::registry_internal
