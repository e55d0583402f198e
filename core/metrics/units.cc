#include "core/metrics/units.h"

#include <cmath>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"

namespace gyrocomp {
namespace {

absl::Status CheckPositive(double value, const char* form) {
  if (std::isfinite(value) && value > 0.0) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat("scale factor ", value, " ", form, " is not a finite positive number"));
}

}  // namespace

absl::StatusOr<ScaleFactor> ScaleFactor::FromHzPerDegPerHour(double hz_per_deg_per_h) {
  if (absl::Status s = CheckPositive(hz_per_deg_per_h, "Hz per deg/h"); !s.ok()) {
    return s;
  }
  return ScaleFactor(hz_per_deg_per_h);
}

absl::StatusOr<ScaleFactor> ScaleFactor::FromArcsecPerPulse(double arcsec_per_pulse) {
  if (absl::Status s = CheckPositive(arcsec_per_pulse, "arcsec per pulse"); !s.ok()) {
    return s;
  }
  const double s_hz = 1.0 / arcsec_per_pulse;
  if (!std::isfinite(s_hz)) {
    return absl::InvalidArgumentError(
        absl::StrCat("scale factor ", arcsec_per_pulse,
                     " arcsec per pulse is too small (its reciprocal overflows)"));
  }
  return ScaleFactor(s_hz);
}

absl::StatusOr<std::optional<ScaleFactor>> ScaleFactorFromEitherForm(double hz_per_deg_per_h,
                                                                     double arcsec_per_pulse) {
  if (hz_per_deg_per_h != 0.0 && arcsec_per_pulse != 0.0) {
    return absl::InvalidArgumentError(absl::StrCat("scale factor given twice (", hz_per_deg_per_h,
                                                   " Hz per deg/h and ", arcsec_per_pulse,
                                                   " arcsec per pulse); give one of the two"));
  }
  absl::StatusOr<ScaleFactor> s;
  if (hz_per_deg_per_h != 0.0) {
    s = ScaleFactor::FromHzPerDegPerHour(hz_per_deg_per_h);
  } else if (arcsec_per_pulse != 0.0) {
    s = ScaleFactor::FromArcsecPerPulse(arcsec_per_pulse);
  } else {
    return std::optional<ScaleFactor>();
  }
  if (!s.ok()) return s.status();
  return std::optional<ScaleFactor>(*s);
}

double ScaleFactor::ArwDegPerSqrtHour(double n_hz_sqrt_s) const {
  return n_hz_sqrt_s / (kSqrtSecondsPerHour * hz_per_deg_per_h_);
}

double ScaleFactor::RrwDegPerHourPerSqrtHour(double k_hz_per_sqrt_s) const {
  return kSqrtSecondsPerHour * k_hz_per_sqrt_s / hz_per_deg_per_h_;
}

double ScaleFactor::RampDegPerHourPerHour(double r_hz_per_s) const {
  return kSecondsPerHour * r_hz_per_s / hz_per_deg_per_h_;
}

}  // namespace gyrocomp
