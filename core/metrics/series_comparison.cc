#include "core/metrics/series_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace gyrocomp {

void SeriesSums::Add(const SeriesSums& other) {
  sum += other.sum;
  sum_sq += other.sum_sq;
  flagged += other.flagged;
  allan.Add(other.allan);
}

std::optional<double> SeriesSums::Std(std::int64_t samples) const {
  if (samples < 1) return std::nullopt;
  const double n = static_cast<double>(samples);
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum_sq / n - mean * mean));
}

void ComparisonSums::Add(const ComparisonSums& other) {
  samples += other.samples;
  primary.Add(other.primary);
  shadow.Add(other.shadow);
}

ComparisonSummary Summarize(const ComparisonSums& sums, double sample_period_s) {
  ComparisonSummary out;
  out.samples = sums.samples;
  out.primary_std_hz = sums.primary.Std(sums.samples).value_or(0.0);
  out.shadow_std_hz = sums.shadow.Std(sums.samples).value_or(0.0);
  out.std_ratio = out.primary_std_hz > 0.0 ? out.shadow_std_hz / out.primary_std_hz : 0.0;
  out.primary_flagged = sums.primary.flagged;
  out.shadow_flagged = sums.shadow.flagged;
  for (int k = 0; k < kAllanOctaves; ++k) {
    const std::optional<double> p = sums.primary.allan.Deviation(k);
    const std::optional<double> s = sums.shadow.allan.Deviation(k);
    if (!p.has_value() || !s.has_value()) continue;
    ComparisonPoint point;
    point.averaging_factor = std::int64_t{1} << k;
    point.tau_s = static_cast<double>(point.averaging_factor) * sample_period_s;
    point.primary_adev_hz = *p;
    point.shadow_adev_hz = *s;
    point.num_diffs = sums.primary.allan.num_diffs[static_cast<std::size_t>(k)];
    out.allan.push_back(point);
  }
  return out;
}

void ComparisonAccumulator::StartRecord() {
  primary_allan_.StartRecord();
  shadow_allan_.StartRecord();
}

void ComparisonAccumulator::Add(std::span<const double> primary_hz,
                                std::span<const double> shadow_hz,
                                std::span<const std::uint32_t> primary_flags,
                                std::span<const std::uint32_t> shadow_flags) {
  for (std::size_t i = 0; i < primary_hz.size(); ++i) {
    const double p = primary_hz[i];
    const double s = shadow_hz[i];
    sums_.primary.sum += p;
    sums_.primary.sum_sq += p * p;
    sums_.shadow.sum += s;
    sums_.shadow.sum_sq += s * s;
    sums_.primary.flagged += primary_flags[i] != 0 ? 1 : 0;
    sums_.shadow.flagged += shadow_flags[i] != 0 ? 1 : 0;
    primary_allan_.Add(p);
    shadow_allan_.Add(s);
  }
  sums_.samples += static_cast<std::int64_t>(primary_hz.size());
}

ComparisonSums ComparisonAccumulator::TakeSums() {
  ComparisonSums taken = sums_;
  taken.primary.allan = primary_allan_.TakeSums();
  taken.shadow.allan = shadow_allan_.TakeSums();
  sums_ = ComparisonSums();
  return taken;
}

}  // namespace gyrocomp
