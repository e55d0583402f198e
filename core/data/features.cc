#include "core/data/features.h"

#include <cstddef>
#include <vector>

#include "core/data/normaliser.h"
#include "core/data/record.h"

namespace gyrocomp {

FeatureSet MakeFeatures(const std::vector<Record>& records, const Normaliser& normaliser) {
  std::size_t total = 0;
  for (const Record& record : records) {
    if (record.size() > kFirstFeatureSample) {
      total += record.size() - kFirstFeatureSample;
    }
  }
  FeatureSet set;
  set.x.reserve(total * kNumFeatures);
  set.y.reserve(total);
  for (const Record& record : records) {
    const std::size_t n = record.size();
    if (n <= kFirstFeatureSample) continue;
    // State restarts with every record: differences never cross records.
    double i_prev2 = normaliser.NormaliseIntensity(record.intensity_v[0]);
    double i_prev = normaliser.NormaliseIntensity(record.intensity_v[1]);
    double b_prev = normaliser.NormaliseBias(record.bias_hz[1]);
    for (std::size_t t = kFirstFeatureSample; t < n; ++t) {
      const double i_t = normaliser.NormaliseIntensity(record.intensity_v[t]);
      const double b_t = normaliser.NormaliseBias(record.bias_hz[t]);
      const double di_t = i_t - i_prev;         // ΔĪ_t
      const double di_prev = i_prev - i_prev2;  // ΔĪ_{t-1}
      set.x.push_back(i_t);
      set.x.push_back(di_t);
      set.x.push_back(di_t - di_prev);  // Δ²Ī_t = ΔĪ_t - ΔĪ_{t-1}
      set.y.push_back(b_t - b_prev);    // Δb̄_t
      i_prev2 = i_prev;
      i_prev = i_t;
      b_prev = b_t;
    }
  }
  return set;
}

}  // namespace gyrocomp
