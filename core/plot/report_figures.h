#ifndef GYROCOMP_CORE_PLOT_REPORT_FIGURES_H_
#define GYROCOMP_CORE_PLOT_REPORT_FIGURES_H_

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/metrics/allan.h"
#include "core/metrics/noise_coefficients.h"
#include "core/metrics/units.h"

namespace gyrocomp {

// The three figures of a compensation report, as standalone SVG documents
// (core/plot/svg_chart.h). `key` names the chart (data-chart) and must be
// unique on a page that shows several; `title` is printed above the plot.
// Thread-safe.

// Raw bias_hz and compensated_bias_hz over t_s, in Hz (series "raw" and
// "compensated"). REQUIRES: the three spans have the same length.
std::string BiasFigureSvg(const std::string& key, const std::string& title,
                          std::span<const double> t_s, std::span<const double> bias_hz,
                          std::span<const double> compensated_bias_hz);

// The predicted drift D_t beside the raw bias moved to start at zero,
// b_t - b_0, both in Hz (series "drift" and "raw-offset"): where the two
// lines agree the model explains the wander. REQUIRES: same lengths.
std::string DriftFigureSvg(const std::string& key, const std::string& title,
                           std::span<const double> t_s, std::span<const double> bias_hz,
                           std::span<const double> predicted_drift_hz);

// What the Allan figure draws besides the two measured curves.
struct AllanFigureOptions {
  // The IEEE Std 952 terms fitted to each curve (core/metrics/
  // noise_coefficients.h): every identified term is drawn as a dashed
  // straight line over the tau range it was fitted on, in its curve's colour
  // (N: slope -1/2, B: flat at 0.664 B, K: +1/2, R: +1), series
  // "fit-before-N" ... "fit-after-R", named in the legend with its value.
  // Null: no fitted lines.
  const NoiseCoefficients* fit_before = nullptr;
  const NoiseCoefficients* fit_after = nullptr;
  // Set: the deviation axis, the lines and the legend values in deg/h
  // (core/metrics/units.h); unset: Hz of beat frequency.
  std::optional<ScaleFactor> scale = std::nullopt;
};

// Overlapping Allan deviation before and after compensation on log-log axes
// (series "before" and "after"), tau in s, deviation in Hz (or deg/h, see
// AllanFigureOptions), with the fitted noise terms when given.
std::string AllanFigureSvg(const std::string& key, const std::string& title,
                           const std::vector<AllanPoint>& before,
                           const std::vector<AllanPoint>& after,
                           const AllanFigureOptions& options = {});

// The line AllanFigureSvg draws for one fitted term: the term alone (the
// other three zero) through ModelAllanDeviation at the two ends of its fit
// range, in the curve's unit (Hz). Empty for a term not identified.
// `member` is one of NoiseCoefficients' four terms.
std::vector<AllanPoint> FittedTermLine(const NoiseCoefficients& c,
                                       NoiseTerm NoiseCoefficients::*member);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_PLOT_REPORT_FIGURES_H_
