#ifndef GYROCOMP_CORE_PLOT_REPORT_FIGURES_H_
#define GYROCOMP_CORE_PLOT_REPORT_FIGURES_H_

#include <span>
#include <string>
#include <vector>

#include "core/metrics/allan.h"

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

// Overlapping Allan deviation before and after compensation on log-log axes
// (series "before" and "after"), tau in s, deviation in Hz.
std::string AllanFigureSvg(const std::string& key, const std::string& title,
                           const std::vector<AllanPoint>& before,
                           const std::vector<AllanPoint>& after);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_PLOT_REPORT_FIGURES_H_
