#ifndef GYROCOMP_CORE_PLOT_SVG_CHART_H_
#define GYROCOMP_CORE_PLOT_SVG_CHART_H_

#include <string>
#include <vector>

namespace gyrocomp {

// One line of a chart: y over x, drawn in `color` and named in the legend.
struct PlotSeries {
  std::string name = "";  // legend text, e.g. "raw bias"
  std::string key = "";   // machine name, written as data-series="key"
  std::string color = "#1f77b4";
  std::vector<double> x = {};
  std::vector<double> y = {};  // same length as x
  bool markers = false;        // a dot on every point (short curves, Allan)
  // SVG stroke-dasharray ("6 3"), for the line and its legend sample; empty:
  // a solid line.
  std::string dash = "";
};

// What the chart shows. Labels carry the unit ("t (s)", "bias (Hz)").
struct ChartSpec {
  std::string key = "";  // written as data-chart="key" on the <svg>
  std::string title = "";
  std::string x_label = "";
  std::string y_label = "";
  bool log_x = false;  // decade ticks; points with x <= 0 are dropped
  bool log_y = false;
  // Size of the drawing in CSS pixels. 900 x 480 is half an A4 page wide at
  // 12 px type when printed at 170 mm.
  int width_px = 900;
  int height_px = 480;
};

// A complete standalone SVG document (XML declaration, xmlns) of the chart:
// frame, axis ticks with labels, axis titles, one <path> per series inside
// <g class="series" data-series="KEY" data-points="N">, and a legend
// between the title and the plot area: one right-aligned row, or as many
// rows as its entries need (the plot area then starts lower).
// Non-finite points (and, on a log axis, non-positive ones) break the line
// instead of being drawn. A series with more points than 4 per horizontal
// pixel is drawn from the minimum and maximum of each pixel column, which
// keeps every excursion visible at a fraction of the size; data-points
// gives the series' original length. A chart without a single drawable
// point still has its frame and the text "no data". Text is XML-escaped.
// Deterministic (same input, same bytes); thread-safe.
std::string RenderSvgChart(const ChartSpec& spec, const std::vector<PlotSeries>& series);

// "1", "0.5", "2e-05", "1e+03": the shortest %g text of a tick value.
std::string TickText(double value);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_PLOT_SVG_CHART_H_
