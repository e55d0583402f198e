#include "sim/monitor_faults.h"

#include <algorithm>
#include <vector>

#include "sim/simulator.h"

namespace gyrocomp::sim {
namespace {

constexpr double kBurstRatePerSample = 1.0 / 1500.0;
constexpr double kStuckRatePerSample = 1.0 / 3000.0;
constexpr double kGapMeanSpacingS = 1800.0;
constexpr std::size_t kGapEndMargin = 60;

// Keeps the entries of v where keep is true, in order.
template <typename T>
void Compact(const std::vector<bool>& keep, std::vector<T>& v) {
  if (v.size() != keep.size()) return;
  std::size_t out = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (keep[i]) v[out++] = v[i];
  }
  v.resize(out);
}

// Maps indices of the full record to the compacted one: new_index[i] is the
// number of kept samples before i. An index whose sample was removed maps to
// the next kept sample (drop_removed false) or is dropped.
void Remap(const std::vector<bool>& keep, const std::vector<std::size_t>& new_index,
           bool drop_removed, std::vector<std::size_t>& indices) {
  std::vector<std::size_t> out;
  for (const std::size_t i : indices) {
    if (!keep[i] && drop_removed) continue;
    out.push_back(new_index[i]);
  }
  out.erase(std::unique(out.begin(), out.end()), out.end());
  indices = std::move(out);
}

}  // namespace

void AddMonitorFaults(const GyroParams& params, Rng& rng, Record& record, GroundTruth& truth) {
  const std::size_t n = record.size();
  std::vector<std::size_t> burst_indices;
  std::size_t busy_until = 0;  // no new fault before this sample
  for (std::size_t i = 1; i + 4 < n; ++i) {
    const double burst = rng.Uniform();
    const double burst_len = 1 + static_cast<double>(rng.Index(3));
    const double burst_amp = rng.Sign() * rng.Uniform(0.003, 0.02);
    const double stuck = rng.Uniform();
    const std::size_t stuck_len = 2 + rng.Index(19);
    if (i < busy_until) continue;
    if (burst < kBurstRatePerSample) {
      const auto len = static_cast<std::size_t>(burst_len);
      for (std::size_t k = 0; k < len; ++k) {
        record.intensity_v[i + k] += burst_amp * rng.Uniform(0.8, 1.2) * params.intensity_nominal_v;
        burst_indices.push_back(i + k);
      }
      busy_until = i + len + 20;
    } else if (stuck < kStuckRatePerSample) {
      const std::size_t end = std::min(n - 1, i + stuck_len);
      for (std::size_t k = i; k < end; ++k) {
        record.intensity_v[k] = record.intensity_v[i - 1];
        truth.intensity_stuck_indices.push_back(k);
      }
      busy_until = end + 20;
    }
  }
  std::vector<std::size_t> merged;
  std::merge(truth.intensity_glitch_indices.begin(), truth.intensity_glitch_indices.end(),
             burst_indices.begin(), burst_indices.end(), std::back_inserter(merged));
  merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  truth.intensity_glitch_indices = std::move(merged);
}

void AddGaps(double sample_period_s, Rng& rng, Record& record, GroundTruth& truth) {
  const std::size_t n = record.size();
  if (n <= 2 * kGapEndMargin + 30) return;
  const double rate = sample_period_s / kGapMeanSpacingS;
  std::vector<bool> keep(n, true);
  for (std::size_t i = kGapEndMargin; i + kGapEndMargin < n; ++i) {
    const double start = rng.Uniform();
    const std::size_t len = 2 + rng.Index(29);
    if (start >= rate || i + len + kGapEndMargin >= n || !keep[i - 1]) continue;
    for (std::size_t k = i; k < i + len; ++k) keep[k] = false;
    ++truth.gaps;
    truth.missing_samples += len;
    i += len;  // at least one kept sample between gaps
  }
  if (truth.gaps == 0) return;
  std::vector<std::size_t> new_index(n);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    new_index[i] = kept;
    if (keep[i]) ++kept;
  }
  for (auto* v : {&record.t_s, &record.bias_hz, &record.intensity_v, &record.temperature_c,
                  &record.current_ma, &truth.drift_hz, &truth.random_walk_hz, &truth.white_noise_hz,
                  &truth.intensity_true_v, &truth.block_temperature_c, &truth.flicker_hz,
                  &truth.block_rate_k_per_min, &truth.hop_scale}) {
    Compact(keep, *v);
  }
  Compact(keep, truth.mode);
  Remap(keep, new_index, false, truth.event_indices);
  Remap(keep, new_index, true, truth.bias_glitch_indices);
  Remap(keep, new_index, true, truth.intensity_glitch_indices);
  Remap(keep, new_index, true, truth.intensity_stuck_indices);
}

}  // namespace gyrocomp::sim
