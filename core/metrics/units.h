#ifndef GYROCOMP_CORE_METRICS_UNITS_H_
#define GYROCOMP_CORE_METRICS_UNITS_H_

#include <optional>

#include "absl/status/statusor.h"

namespace gyrocomp {

// A ring laser gyro's scale factor S: beat frequency per input rate,
// f [Hz] = S · Ω. gyrocomp works in Hz of beat frequency (the bias b is the
// beat frequency at zero rate); a scale factor turns every Hz figure into
// the rate the gyro would report, in °/h.
//
// Two forms are accepted, one is stored (S in Hz per °/h):
//  - S in Hz per °/h;
//  - the pulse weight w in arcsec per pulse, the reciprocal form. One pulse
//    is one beat period, so the rate in arcsec/s is f · w. Since
//    1 °/h = 3600 arcsec / 3600 s = 1 arcsec/s exactly, f = Ω[°/h] / w, i.e.
//      S [Hz per °/h] = 1 / w [arcsec per pulse].
//    Worked example: w = 0.5 arcsec/pulse gives S = 2 Hz per °/h, and a
//    bias of 0.01 Hz reads 0.005 °/h.
//
// The Allan noise coefficients (core/metrics/noise_coefficients.h) convert
// with the same S and the hour/second change (1 h = 3600 s, √h = 60 √s):
//   N [°/√h]    = N [Hz·√s] / (60 S)     (σ at τ = 1 h in °/h)
//   K [°/h/√h]  = 60 K [Hz/√s] / S       (σ at τ = 3 h in °/h)
//   R [°/h/h]   = 3600 R [Hz/s] / S
//   B [°/h]     = B [Hz] / S, and the same for any deviation in Hz.
// Plain value type, thread-safe.
class ScaleFactor {
 public:
  // INVALID_ARGUMENT unless the value is finite and > 0 (the message names
  // the form and the value).
  static absl::StatusOr<ScaleFactor> FromHzPerDegPerHour(double hz_per_deg_per_h);
  static absl::StatusOr<ScaleFactor> FromArcsecPerPulse(double arcsec_per_pulse);

  double hz_per_deg_per_h() const { return hz_per_deg_per_h_; }
  // 1 / hz_per_deg_per_h().
  double arcsec_per_pulse() const { return 1.0 / hz_per_deg_per_h_; }

  // A rate or deviation in Hz as °/h, and back.
  double DegPerHour(double hz) const { return hz / hz_per_deg_per_h_; }
  double Hz(double deg_per_h) const { return deg_per_h * hz_per_deg_per_h_; }

  // Noise coefficients from their native forms (see above).
  double ArwDegPerSqrtHour(double n_hz_sqrt_s) const;
  double RrwDegPerHourPerSqrtHour(double k_hz_per_sqrt_s) const;
  double RampDegPerHourPerHour(double r_hz_per_s) const;

 private:
  explicit ScaleFactor(double hz_per_deg_per_h) : hz_per_deg_per_h_(hz_per_deg_per_h) {}
  double hz_per_deg_per_h_;
};

// A scale factor given in at most one of its two forms, 0 meaning "not
// given" (as in the protocol's TrainSpec and SetScaleFactorRequest):
// nullopt when both are 0, the scale factor when exactly one is set.
// INVALID_ARGUMENT when both are set (naming both) or the one set is not
// finite and > 0.
absl::StatusOr<std::optional<ScaleFactor>> ScaleFactorFromEitherForm(double hz_per_deg_per_h,
                                                                     double arcsec_per_pulse);

// Seconds per hour and √(s per h).
inline constexpr double kSecondsPerHour = 3600.0;
inline constexpr double kSqrtSecondsPerHour = 60.0;

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_METRICS_UNITS_H_
