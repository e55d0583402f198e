#include "core/train/validation_trace.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace gyrocomp {
namespace {

// Block means of `values` in blocks of k samples (the header's rule),
// rounded for the report.
std::vector<double> BlockMeans(std::span<const double> values, std::size_t k) {
  std::vector<double> out;
  out.reserve((values.size() + k - 1) / k);
  for (std::size_t start = 0; start < values.size(); start += k) {
    const std::size_t end = std::min(values.size(), start + k);
    double sum = 0.0;
    for (std::size_t t = start; t < end; ++t) sum += values[t];
    out.push_back(RoundForTrace(sum / static_cast<double>(end - start)));
  }
  return out;
}

}  // namespace

int TracePointsPerRecord(std::size_t scored_records) {
  const std::size_t traced =
      std::clamp<std::size_t>(scored_records, 1, static_cast<std::size_t>(kMaxTracedRecords));
  return std::min(kMaxTracePointsPerRecord, kTracePointBudget / static_cast<int>(traced));
}

double RoundForTrace(double v) {
  if (!std::isfinite(v)) return v;
  // "%.{digits-1}e" in scientific form: d.dddddde+XX, at most 32 chars.
  char text[32];
  const std::to_chars_result printed =
      std::to_chars(text, text + sizeof(text), v, std::chars_format::scientific, kTraceDigits - 1);
  double rounded = v;
  std::from_chars(text, printed.ptr, rounded);
  return rounded;
}

void KeepValidationTrace(std::size_t index, std::size_t scored_records, const std::string& name,
                         std::span<const double> t_s, std::span<const double> bias_hz,
                         std::span<const double> compensated_bias_hz,
                         std::span<const double> predicted_drift_hz, const RecordScore& score,
                         std::vector<ValidationTrace>* traces) {
  if (traces == nullptr || index >= static_cast<std::size_t>(kMaxTracedRecords)) return;
  const std::size_t n = t_s.size();
  const auto points = static_cast<std::size_t>(TracePointsPerRecord(scored_records));
  const std::size_t k = std::max<std::size_t>(1, (n + points - 1) / points);
  ValidationTrace trace{.name = name,
                        .index = static_cast<int>(index),
                        .num_samples = static_cast<std::int64_t>(n),
                        .samples_per_point = static_cast<int>(k),
                        .t_s = BlockMeans(t_s, k),
                        .bias_hz = BlockMeans(bias_hz, k),
                        .compensated_bias_hz = BlockMeans(compensated_bias_hz, k),
                        .predicted_drift_hz = BlockMeans(predicted_drift_hz, k),
                        .tau_s = {},
                        .adev_before_hz = {},
                        .adev_after_hz = {}};
  // The score's curves share their taus (one grid for one length).
  const std::size_t taus = std::min(score.adev_before.size(), score.adev_after.size());
  for (std::size_t i = 0; i < taus; ++i) {
    trace.tau_s.push_back(RoundForTrace(score.adev_before[i].tau_s));
    trace.adev_before_hz.push_back(RoundForTrace(score.adev_before[i].adev_hz));
    trace.adev_after_hz.push_back(RoundForTrace(score.adev_after[i].adev_hz));
  }
  traces->push_back(std::move(trace));
}

}  // namespace gyrocomp
