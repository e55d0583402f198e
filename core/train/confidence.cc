#include "core/train/confidence.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/live/live_score.h"
#include "core/train/confidence_level.h"

namespace gyrocomp {
namespace {

constexpr std::size_t kWindow = kConfidenceWindow;
constexpr std::size_t kFirst = 2 * kWindow - 1;

// |e(t)| / s(t) of every sample t >= 2w - 1 of every trace (infinite where
// s is 0 and e is not).
std::vector<double> Ratios(const std::vector<HeldOutTrace>& traces) {
  std::vector<double> ratios;
  for (const HeldOutTrace& trace : traces) {
    const std::vector<double> e = DriftErrorEstimate(trace.compensated);
    for (std::size_t k = 0; k < e.size(); ++k) {
      const double s = trace.spread[k + kFirst];
      const double a = std::abs(e[k]);
      ratios.push_back(s > 0.0 ? a / s : (a > 0.0 ? std::numeric_limits<double>::infinity() : 0.0));
    }
  }
  return ratios;
}

// `fn` applied to the live-path traces of `model` over `records`.
template <typename Fn>
auto OnLiveTraces(const Model& model, const std::vector<Record>& records, Fn fn) {
  std::vector<LiveRun> runs;
  for (const Record& r : records) runs.push_back(RunLive(model, r));
  std::vector<HeldOutTrace> traces;
  for (const LiveRun& run : runs) {
    traces.push_back({run.compensation.compensated_bias_hz, run.drift_sigma_hz});
  }
  return fn(traces);
}

}  // namespace

std::vector<double> DriftErrorEstimate(std::span<const double> c) {
  std::vector<double> e;
  if (c.size() < kFirst + 1) return e;
  double start = 0.0;
  for (std::size_t t = 0; t < kWindow; ++t) start += c[t];
  start /= static_cast<double>(kWindow);
  // The running window sum is recomputed every window to keep rounding
  // from accumulating over long records.
  double sum = 0.0;
  for (std::size_t t = kFirst + 1 - kWindow; t <= kFirst; ++t) sum += c[t];
  e.reserve(c.size() - kFirst);
  for (std::size_t t = kFirst; t < c.size(); ++t) {
    if (t > kFirst) {
      if ((t - kFirst) % kWindow == 0) {
        sum = 0.0;
        for (std::size_t u = t + 1 - kWindow; u <= t; ++u) sum += c[u];
      } else {
        sum += c[t] - c[t - kWindow];
      }
    }
    e.push_back(sum / static_cast<double>(kWindow) - start);
  }
  return e;
}

ConfidenceCalibration CalibrateConfidence(const std::vector<HeldOutTrace>& traces) {
  std::vector<std::vector<double>> per_record;
  std::vector<double> ratios;
  for (const HeldOutTrace& trace : traces) {
    per_record.push_back(Ratios({trace}));
    std::sort(per_record.back().begin(), per_record.back().end());
    ratios.insert(ratios.end(), per_record.back().begin(), per_record.back().end());
  }
  ConfidenceCalibration out;
  out.samples = static_cast<long>(ratios.size());
  if (out.samples < kMinCalibrationSamples) return out;
  out.level = CrossValidatedLevel(per_record, kOneSigmaCoverage, kMaxCalibrationLevel);
  const auto rank = static_cast<std::size_t>(
      std::max(0.0, std::ceil(out.level * static_cast<double>(ratios.size())) - 1.0));
  std::nth_element(ratios.begin(), ratios.begin() + static_cast<std::ptrdiff_t>(rank),
                   ratios.end());
  const double scale = ratios[rank];
  if (!std::isfinite(scale) || !(scale > 0.0)) return ConfidenceCalibration{.samples = out.samples};
  out.scale = scale;
  const auto inside =
      std::count_if(ratios.begin(), ratios.end(), [scale](double r) { return r <= scale; });
  out.coverage = static_cast<double>(inside) / static_cast<double>(ratios.size());
  return out;
}

double ConfidenceCoverage(const std::vector<HeldOutTrace>& traces) {
  const std::vector<double> ratios = Ratios(traces);
  if (ratios.empty()) return 0.0;
  const auto inside =
      std::count_if(ratios.begin(), ratios.end(), [](double r) { return r <= 1.0; });
  return static_cast<double>(inside) / static_cast<double>(ratios.size());
}

ConfidenceCalibration CalibrateOnLivePath(const Model& model, const std::vector<Record>& records) {
  Model unit = model;
  unit.confidence_scale = 1.0;
  return OnLiveTraces(unit, records, CalibrateConfidence);
}

ConfidenceCalibration CalibrateOnHeldOutRuns(const std::vector<RecordTrace>& runs) {
  std::vector<HeldOutTrace> traces;
  for (const RecordTrace& r : runs) traces.push_back({r.compensated_bias_hz, r.drift_sigma_hz});
  return CalibrateConfidence(traces);
}

double LiveConfidenceCoverage(const Model& model, const std::vector<Record>& records) {
  if (!model.has_confidence()) return 0.0;
  return OnLiveTraces(model, records, ConfidenceCoverage);
}

}  // namespace gyrocomp
