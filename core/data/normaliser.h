#ifndef GYROCOMP_CORE_DATA_NORMALISER_H_
#define GYROCOMP_CORE_DATA_NORMALISER_H_

#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"

namespace gyrocomp {

// Min-max normaliser fitted once on the training records and stored with the
// model:  b̄ = (b - bias_min_hz) / (bias_max_hz - bias_min_hz),
//         Ī = (I - intensity_min_v) / (intensity_max_v - intensity_min_v).
// A value outside the training range maps outside [0, 1]; that is allowed.
struct Normaliser {
  double bias_min_hz = 0.0;
  double bias_max_hz = 1.0;
  double intensity_min_v = 0.0;
  double intensity_max_v = 1.0;

  double bias_span_hz() const { return bias_max_hz - bias_min_hz; }
  double intensity_span_v() const { return intensity_max_v - intensity_min_v; }
  double NormaliseBias(double bias_hz) const { return (bias_hz - bias_min_hz) / bias_span_hz(); }
  double NormaliseIntensity(double intensity_v) const {
    return (intensity_v - intensity_min_v) / intensity_span_v();
  }

  // Fits over every sample of every record. INVALID_ARGUMENT when there are
  // no samples or a span is zero (a constant channel carries no information).
  static absl::StatusOr<Normaliser> Fit(const std::vector<Record>& records);
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_NORMALISER_H_
