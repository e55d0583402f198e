#ifndef GYROCOMP_CORE_DATA_FEATURES_H_
#define GYROCOMP_CORE_DATA_FEATURES_H_

#include <vector>

#include "core/data/normaliser.h"
#include "core/data/record.h"

namespace gyrocomp {

// Number of network inputs: [Ī_t, ΔĪ_t, Δ²Ī_t].
inline constexpr int kNumFeatures = 3;
// The first sample with a complete feature vector: Δ²Ī_t needs Ī_{t-2}.
inline constexpr int kFirstFeatureSample = 2;

// Training pairs from records, computed inside one record only:
//   x_t = [Ī_t, Ī_t - Ī_{t-1}, Ī_t - 2 Ī_{t-1} + Ī_{t-2}]
//   y_t = b̄_t - b̄_{t-1}
// for t = 2 .. n-1 of each record (records shorter than 3 contribute none),
// records in order. In floating point Δ²Ī_t is evaluated as
// (Ī_t - Ī_{t-1}) - (Ī_{t-1} - Ī_{t-2}), i.e. ΔĪ_t - ΔĪ_{t-1}, the same
// order a streaming compensator holding ΔĪ_{t-1} uses.
// x is kNumFeatures x N (one column per sample), y has N entries.
struct FeatureSet {
  std::vector<double> x;  // column-major kNumFeatures x N
  std::vector<double> y;  // N
  int num_samples() const { return static_cast<int>(y.size()); }
};

FeatureSet MakeFeatures(const std::vector<Record>& records, const Normaliser& normaliser);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_FEATURES_H_
