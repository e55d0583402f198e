#include "core/metrics/score.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/metrics/allan.h"
#include "core/metrics/noise_coefficients.h"
#include "core/metrics/pooled.h"
#include "core/metrics/stability.h"
#include "core/metrics/statistics.h"

namespace gyrocomp {
namespace {

// Stability at `averaging_s`, or nullopt when the record is too short or
// sampled more slowly than the averaging.
std::optional<BiasStabilityResult> StabilityOrNone(const std::vector<double>& values,
                                                   double sample_period_s, double averaging_s) {
  if (sample_period_s > averaging_s) return std::nullopt;
  absl::StatusOr<BiasStabilityResult> result = BiasStability(values, sample_period_s, averaging_s);
  if (!result.ok()) return std::nullopt;
  return *result;
}

void FillStability(const std::vector<double>& bias_hz,
                   const std::vector<double>& compensated_bias_hz, double sample_period_s,
                   double averaging_s, std::optional<double>* before, std::optional<double>* after,
                   std::int64_t* blocks) {
  const std::optional<BiasStabilityResult> b =
      StabilityOrNone(bias_hz, sample_period_s, averaging_s);
  const std::optional<BiasStabilityResult> a =
      StabilityOrNone(compensated_bias_hz, sample_period_s, averaging_s);
  if (!b.has_value() || !a.has_value()) return;  // same length: both or none
  *before = b->stability_hz;
  *after = a->stability_hz;
  *blocks = b->num_blocks;
}

absl::Status CheckFinite(const std::vector<double>& values, const char* name) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return absl::InvalidArgumentError(absl::StrCat("sample ", i, ": ", name, " is not finite"));
    }
  }
  return absl::OkStatus();
}

void PoolOptional(const std::optional<double>& value, std::int64_t blocks, PooledStd* pool) {
  if (value.has_value()) pool->Add(*value, static_cast<double>(blocks - 1));
}

// Pools Allan curves tau by tau.
class AllanPool {
 public:
  void Add(const std::vector<AllanPoint>& curve) {
    for (const AllanPoint& p : curve) {
      Entry& e = by_tau_[p.tau_s];
      e.averaging_factor = p.averaging_factor;
      e.weighted_avar += static_cast<double>(p.num_terms) * p.adev_hz * p.adev_hz;
      e.terms += p.num_terms;
    }
  }
  std::vector<AllanPoint> Curve() const {
    std::vector<AllanPoint> curve;
    for (const auto& [tau_s, e] : by_tau_) {
      AllanPoint p;
      p.averaging_factor = e.averaging_factor;
      p.tau_s = tau_s;
      p.adev_hz = std::sqrt(e.weighted_avar / static_cast<double>(e.terms));
      p.num_terms = e.terms;
      curve.push_back(p);
    }
    return curve;
  }

 private:
  struct Entry {
    int averaging_factor = 0;
    double weighted_avar = 0.0;
    std::int64_t terms = 0;
  };
  std::map<double, Entry> by_tau_;
};

}  // namespace

RecordScore ScoreCompensation(const std::vector<double>& t_s, const std::vector<double>& bias_hz,
                              const std::vector<double>& compensated_bias_hz,
                              double sample_period_s) {
  const std::size_t n = bias_hz.size();
  RecordScore score;
  score.num_samples = static_cast<std::int64_t>(n);
  score.sample_period_s = sample_period_s > 0.0
                              ? sample_period_s
                              : (t_s.back() - t_s.front()) / static_cast<double>(n - 1);

  score.std_before_hz = StdDev(bias_hz);
  score.std_after_hz = StdDev(compensated_bias_hz);
  score.ratio = StdRatio(score.std_after_hz, score.std_before_hz);

  // Δc_t for t = 2 .. n-1.
  double sum_sq = 0.0;
  for (std::size_t t = 2; t < n; ++t) {
    const double step = compensated_bias_hz[t] - compensated_bias_hz[t - 1];
    sum_sq += step * step;
  }
  score.num_steps = static_cast<std::int64_t>(n - 2);
  score.step_rmse_hz = std::sqrt(sum_sq / static_cast<double>(n - 2));

  FillStability(bias_hz, compensated_bias_hz, score.sample_period_s, kShortStabilityAveragingS,
                &score.stability_10s_before_hz, &score.stability_10s_after_hz,
                &score.stability_10s_blocks);
  FillStability(bias_hz, compensated_bias_hz, score.sample_period_s, kLongStabilityAveragingS,
                &score.stability_100s_before_hz, &score.stability_100s_after_hz,
                &score.stability_100s_blocks);

  score.adev_before = OverlappingAllanCurve(bias_hz, score.sample_period_s);
  score.adev_after = OverlappingAllanCurve(compensated_bias_hz, score.sample_period_s);
  score.noise_before = FitNoiseCoefficients(score.adev_before);
  score.noise_after = FitNoiseCoefficients(score.adev_after);
  return score;
}

absl::Status ValidateScoreInputs(const std::vector<double>& t_s, const std::vector<double>& bias_hz,
                                 const std::vector<double>& compensated_bias_hz,
                                 double sample_period_s) {
  if (bias_hz.size() != t_s.size() || compensated_bias_hz.size() != t_s.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("lengths differ: t_s has ", t_s.size(), ", bias_hz ", bias_hz.size(),
                     ", compensated_bias_hz ", compensated_bias_hz.size(), " samples"));
  }
  if (t_s.size() < 3) {
    return absl::InvalidArgumentError(
        absl::StrCat(t_s.size(), " samples, at least 3 are needed to score a record"));
  }
  if (std::isnan(sample_period_s) || std::isinf(sample_period_s)) {
    return absl::InvalidArgumentError("sample_period_s is not finite");
  }
  if (absl::Status s = CheckFinite(t_s, "t_s"); !s.ok()) return s;
  if (absl::Status s = CheckFinite(bias_hz, "bias_hz"); !s.ok()) return s;
  if (absl::Status s = CheckFinite(compensated_bias_hz, "compensated_bias_hz"); !s.ok()) {
    return s;
  }
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    if (!(t_s[i] > t_s[i - 1])) {
      return absl::InvalidArgumentError(absl::StrCat("sample ", i,
                                                     ": t_s is not greater than the previous "
                                                     "sample's"));
    }
  }
  return absl::OkStatus();
}

OverallScore AggregateScores(const std::vector<RecordScore>& records) {
  OverallScore overall;
  PooledRatio stds;
  PooledStd s10_before, s10_after, s100_before, s100_after;
  PooledRms steps;
  AllanPool adev_before, adev_after;
  for (const RecordScore& r : records) {
    ++overall.num_records;
    overall.num_samples += r.num_samples;
    const auto dof = static_cast<double>(r.num_samples - 1);
    stds.Add(r.std_before_hz, r.std_after_hz, dof);
    steps.AddRms(r.step_rmse_hz, r.num_steps);
    PoolOptional(r.stability_10s_before_hz, r.stability_10s_blocks, &s10_before);
    PoolOptional(r.stability_10s_after_hz, r.stability_10s_blocks, &s10_after);
    PoolOptional(r.stability_100s_before_hz, r.stability_100s_blocks, &s100_before);
    PoolOptional(r.stability_100s_after_hz, r.stability_100s_blocks, &s100_after);
    adev_before.Add(r.adev_before);
    adev_after.Add(r.adev_after);
  }
  overall.std_before_hz = stds.before();
  overall.std_after_hz = stds.after();
  overall.ratio = stds.Ratio();
  overall.num_steps = steps.count();
  overall.step_rmse_hz = steps.Value();
  overall.stability_10s_before_hz = s10_before.OptionalValue();
  overall.stability_10s_after_hz = s10_after.OptionalValue();
  overall.stability_100s_before_hz = s100_before.OptionalValue();
  overall.stability_100s_after_hz = s100_after.OptionalValue();
  overall.adev_before = adev_before.Curve();
  overall.adev_after = adev_after.Curve();
  overall.noise_before = FitNoiseCoefficients(overall.adev_before);
  overall.noise_after = FitNoiseCoefficients(overall.adev_after);
  return overall;
}

}  // namespace gyrocomp
