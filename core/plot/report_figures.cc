#include "core/plot/report_figures.h"

#include <cstdio>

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

// `points` in Hz, drawn in Hz or (divided by the scale factor) deg/h.
PlotSeries AllanSeries(const char* name, const char* key, const char* color,
                       const std::vector<AllanPoint>& points,
                       const std::optional<ScaleFactor>& scale) {
  PlotSeries s{.name = name, .key = key, .color = color, .markers = true};
  for (const AllanPoint& p : points) {
    s.x.push_back(p.tau_s);
    s.y.push_back(scale ? scale->DegPerHour(p.adev_hz) : p.adev_hz);
  }
  return s;
}

// One IEEE Std 952 term: its letter, the slope it has on the plot, its
// value's text in Hz and in deg/h units, and its dash pattern.
struct FittedTerm {
  const char* letter;
  NoiseTerm NoiseCoefficients::*member;
  const char* hz_unit;
  const char* deg_unit;
  double (*to_deg)(const ScaleFactor&, double);
  const char* dash;
};

constexpr FittedTerm kFittedTerms[] = {
    {"N", &NoiseCoefficients::angle_random_walk, "Hz\u00b7\u221as", "\u00b0/\u221ah",
     [](const ScaleFactor& s, double v) { return s.ArwDegPerSqrtHour(v); }, "9 4"},
    {"B", &NoiseCoefficients::bias_instability, "Hz", "\u00b0/h",
     [](const ScaleFactor& s, double v) { return s.DegPerHour(v); }, "3 3"},
    {"K", &NoiseCoefficients::rate_random_walk, "Hz/\u221as", "\u00b0/h/\u221ah",
     [](const ScaleFactor& s, double v) { return s.RrwDegPerHourPerSqrtHour(v); }, "12 3 3 3"},
    {"R", &NoiseCoefficients::rate_ramp, "Hz/s", "\u00b0/h/h",
     [](const ScaleFactor& s, double v) { return s.RampDegPerHourPerHour(v); }, "5 5"},
};

// The dashed lines of the identified terms of one curve's fit.
void AddFittedLines(const NoiseCoefficients& c, const char* curve, const char* color,
                    const std::optional<ScaleFactor>& scale, std::vector<PlotSeries>* series) {
  for (const FittedTerm& term : kFittedTerms) {
    const std::vector<AllanPoint> line = FittedTermLine(c, term.member);
    if (line.empty()) continue;
    const double value = (c.*term.member).value;
    char text[96];
    std::snprintf(text, sizeof text, "%s %s: %.3g %s", term.letter, curve,
                  scale ? term.to_deg(*scale, value) : value, scale ? term.deg_unit : term.hz_unit);
    PlotSeries s = AllanSeries("", "", color, line, scale);
    s.name = text;
    s.key = std::string("fit-") + curve + "-" + term.letter;
    s.markers = false;
    s.dash = term.dash;
    series->push_back(std::move(s));
  }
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

std::vector<AllanPoint> FittedTermLine(const NoiseCoefficients& c,
                                       NoiseTerm NoiseCoefficients::*member) {
  const NoiseTerm& term = c.*member;
  if (!term.identified || !(term.tau_min_s > 0.0) || !(term.tau_max_s >= term.tau_min_s)) {
    return {};
  }
  NoiseCoefficients alone;
  alone.*member = term;
  return {
      AllanPoint{.tau_s = term.tau_min_s, .adev_hz = ModelAllanDeviation(alone, term.tau_min_s)},
      AllanPoint{.tau_s = term.tau_max_s, .adev_hz = ModelAllanDeviation(alone, term.tau_max_s)}};
}

std::string AllanFigureSvg(const std::string& key, const std::string& title,
                           const std::vector<AllanPoint>& before,
                           const std::vector<AllanPoint>& after,
                           const AllanFigureOptions& options) {
  const ChartSpec spec{
      .key = key,
      .title = title,
      .x_label = "averaging time tau (s)",
      .y_label = options.scale ? "Allan deviation (\u00b0/h)" : "Allan deviation (Hz)",
      .log_x = true,
      .log_y = true};
  std::vector<PlotSeries> series = {
      AllanSeries("before compensation", "before", kRawColor, before, options.scale),
      AllanSeries("after compensation", "after", kCompensatedColor, after, options.scale)};
  if (options.fit_before != nullptr) {
    AddFittedLines(*options.fit_before, "before", kRawColor, options.scale, &series);
  }
  if (options.fit_after != nullptr) {
    AddFittedLines(*options.fit_after, "after", kCompensatedColor, options.scale, &series);
  }
  return RenderSvgChart(spec, series);
}

}  // namespace gyrocomp
