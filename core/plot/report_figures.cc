#include "core/plot/report_figures.h"

#include "core/plot/svg_chart.h"

namespace gyrocomp {
namespace {

// Colour-blind-safe pair (Okabe-Ito): raw / before orange, compensated /
// after blue.
constexpr const char* kRawColor = "#e69f00";
constexpr const char* kCompensatedColor = "#0072b2";

std::vector<double> Copy(std::span<const double> values) {
  return std::vector<double>(values.begin(), values.end());
}

PlotSeries AllanSeries(const char* name, const char* key, const char* color,
                       const std::vector<AllanPoint>& points) {
  PlotSeries s{.name = name, .key = key, .color = color, .markers = true};
  for (const AllanPoint& p : points) {
    s.x.push_back(p.tau_s);
    s.y.push_back(p.adev_hz);
  }
  return s;
}

}  // namespace

std::string BiasFigureSvg(const std::string& key, const std::string& title,
                          std::span<const double> t_s, std::span<const double> bias_hz,
                          std::span<const double> compensated_bias_hz) {
  const ChartSpec spec{.key = key, .title = title, .x_label = "time t (s)", .y_label = "bias (Hz)"};
  return RenderSvgChart(spec, {PlotSeries{.name = "raw bias",
                                          .key = "raw",
                                          .color = kRawColor,
                                          .x = Copy(t_s),
                                          .y = Copy(bias_hz)},
                               PlotSeries{.name = "compensated bias",
                                          .key = "compensated",
                                          .color = kCompensatedColor,
                                          .x = Copy(t_s),
                                          .y = Copy(compensated_bias_hz)}});
}

std::string DriftFigureSvg(const std::string& key, const std::string& title,
                           std::span<const double> t_s, std::span<const double> bias_hz,
                           std::span<const double> predicted_drift_hz) {
  std::vector<double> offset(bias_hz.size());
  for (std::size_t i = 0; i < bias_hz.size(); ++i) offset[i] = bias_hz[i] - bias_hz[0];
  const ChartSpec spec{
      .key = key, .title = title, .x_label = "time t (s)", .y_label = "bias change (Hz)"};
  return RenderSvgChart(spec, {PlotSeries{.name = "raw bias - first sample",
                                          .key = "raw-offset",
                                          .color = kRawColor,
                                          .x = Copy(t_s),
                                          .y = std::move(offset)},
                               PlotSeries{.name = "predicted drift",
                                          .key = "drift",
                                          .color = "#009e73",
                                          .x = Copy(t_s),
                                          .y = Copy(predicted_drift_hz)}});
}

std::string AllanFigureSvg(const std::string& key, const std::string& title,
                           const std::vector<AllanPoint>& before,
                           const std::vector<AllanPoint>& after) {
  const ChartSpec spec{.key = key,
                       .title = title,
                       .x_label = "averaging time tau (s)",
                       .y_label = "Allan deviation (Hz)",
                       .log_x = true,
                       .log_y = true};
  return RenderSvgChart(spec,
                        {AllanSeries("before compensation", "before", kRawColor, before),
                         AllanSeries("after compensation", "after", kCompensatedColor, after)});
}

}  // namespace gyrocomp
