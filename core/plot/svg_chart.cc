#include "core/plot/svg_chart.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace gyrocomp {
namespace {

// Plot area inside the drawing, CSS pixels.
constexpr double kLeft = 88.0;
constexpr double kRight = 24.0;
constexpr double kTop = 64.0;          // title, then the legend row
constexpr double kLegendRowPx = 20.0;  // each further legend row moves the plot down
constexpr double kBottom = 64.0;
constexpr int kFontPx = 14;
// More points than this per horizontal pixel are drawn as min/max columns.
constexpr double kMaxPointsPerPixel = 4.0;

std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

bool Drawable(double v, bool log) { return std::isfinite(v) && (!log || v > 0.0); }

// One axis: the data range mapped onto [pixel_lo, pixel_hi].
struct Axis {
  bool log = false;
  double lo = 0.0;  // in data units (log axes: > 0)
  double hi = 1.0;
  double pixel_lo = 0.0;
  double pixel_hi = 1.0;
  std::vector<double> ticks;

  double ToPixel(double v) const {
    const double a = log ? std::log10(lo) : lo;
    const double b = log ? std::log10(hi) : hi;
    const double u = log ? std::log10(v) : v;
    return pixel_lo + (u - a) / (b - a) * (pixel_hi - pixel_lo);
  }
};

// Linear: the range padded by 4 % and ticks at a 1-2-5 step giving 4..10
// ticks. Log: whole decades, a tick on each (at most ~12 labelled).
Axis MakeAxis(double min, double max, bool log, double pixel_lo, double pixel_hi) {
  Axis axis;
  axis.log = log;
  axis.pixel_lo = pixel_lo;
  axis.pixel_hi = pixel_hi;
  if (log) {
    int first = static_cast<int>(std::floor(std::log10(min)));
    int last = static_cast<int>(std::ceil(std::log10(max)));
    if (last <= first) last = first + 1;
    axis.lo = std::pow(10.0, first);
    axis.hi = std::pow(10.0, last);
    const int every = std::max(1, (last - first + 11) / 12);
    for (int e = first; e <= last; e += every) axis.ticks.push_back(std::pow(10.0, e));
    return axis;
  }
  if (!(max > min)) {
    const double half = min == 0.0 ? 1.0 : std::abs(min) * 0.1;
    min -= half;
    max += half;
  }
  const double pad = (max - min) * 0.04;
  axis.lo = min - pad;
  axis.hi = max + pad;
  const double raw_step = (axis.hi - axis.lo) / 6.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw_step)));
  double step = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * decade;
    if ((axis.hi - axis.lo) / step <= 8.0) break;
  }
  for (double t = std::ceil(axis.lo / step) * step; t <= axis.hi + step * 1e-9; t += step) {
    axis.ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return axis;
}

// The path data ("M x y L x y ...") of one series; non-drawable points
// start a new subpath.
std::string SeriesPath(const PlotSeries& s, const Axis& x, const Axis& y, double plot_width_px) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  std::string d;
  bool pen_down = false;
  auto add = [&](double px, double py) {
    absl::StrAppend(&d, pen_down ? "L" : "M", absl::StrFormat("%.1f %.1f", px, py));
    pen_down = true;
  };
  const bool decimate = static_cast<double>(n) > kMaxPointsPerPixel * plot_width_px;
  if (!decimate) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!Drawable(s.x[i], x.log) || !Drawable(s.y[i], y.log)) {
        pen_down = false;
        continue;
      }
      add(x.ToPixel(s.x[i]), y.ToPixel(s.y[i]));
    }
    return d;
  }
  // Min/max per pixel column, in the order they occur.
  long column = std::numeric_limits<long>::min();
  std::optional<std::pair<std::size_t, double>> lo, hi;
  auto flush = [&] {
    if (!lo) return;
    const double px = static_cast<double>(column);
    if (lo->first <= hi->first) {
      add(px, y.ToPixel(lo->second));
      if (hi->first != lo->first) add(px, y.ToPixel(hi->second));
    } else {
      add(px, y.ToPixel(hi->second));
      add(px, y.ToPixel(lo->second));
    }
    lo.reset();
    hi.reset();
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!Drawable(s.x[i], x.log) || !Drawable(s.y[i], y.log)) {
      flush();
      pen_down = false;
      continue;
    }
    const long c = std::lround(x.ToPixel(s.x[i]));
    if (c != column) {
      flush();
      column = c;
    }
    if (!lo || s.y[i] < lo->second) lo = {i, s.y[i]};
    if (!hi || s.y[i] > hi->second) hi = {i, s.y[i]};
  }
  flush();
  return d;
}

// Where each legend entry starts (x of its line sample) and on which row:
// entries fill rows of the width [left, right] in order, each row
// right-aligned; ~7.5 px per character at the 14 px font.
// ` stroke-dasharray="..."` for a dashed series, else nothing.
std::string DashAttribute(const PlotSeries& s) {
  return s.dash.empty() ? std::string() : " stroke-dasharray=\"" + Escape(s.dash) + "\"";
}

struct LegendLayout {
  std::vector<double> x;
  std::vector<int> row;
  int rows = 1;
};

LegendLayout LayoutLegend(const std::vector<PlotSeries>& series, double left, double right) {
  auto width = [&](std::size_t i) {
    return 34.0 + 7.5 * static_cast<double>(series[i].name.size()) + 16.0;
  };
  LegendLayout layout;
  layout.x.resize(series.size());
  layout.row.resize(series.size());
  std::vector<std::vector<std::size_t>> rows(1);
  double used = 0.0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (!rows.back().empty() && used + width(i) > right - left) {
      rows.emplace_back();
      used = 0.0;
    }
    rows.back().push_back(i);
    used += width(i);
  }
  layout.rows = static_cast<int>(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x_pos = right;
    for (std::size_t k = rows[r].size(); k-- > 0;) {
      const std::size_t i = rows[r][k];
      x_pos -= width(i);
      layout.x[i] = x_pos;
      layout.row[i] = static_cast<int>(r);
    }
  }
  return layout;
}

}  // namespace

std::string TickText(double value) {
  if (value == 0.0) return "0";
  char buffer[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  // Tick values are rounded multiples of the step; 6 significant digits
  // keeps float noise (0.30000000000000004) out of the label.
  std::snprintf(buffer, sizeof buffer, "%.6g", std::strtod(buffer, nullptr));
  return buffer;
}

std::string RenderSvgChart(const ChartSpec& spec, const std::vector<PlotSeries>& series) {
  const double width = spec.width_px;
  const double height = spec.height_px;
  const double plot_right = width - kRight;
  const double plot_bottom = height - kBottom;
  const LegendLayout legend = LayoutLegend(series, kLeft, plot_right);
  const double top = kTop + kLegendRowPx * (legend.rows - 1);

  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (const PlotSeries& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!Drawable(s.x[i], spec.log_x) || !Drawable(s.y[i], spec.log_y)) continue;
      x_min = std::min(x_min, s.x[i]);
      x_max = std::max(x_max, s.x[i]);
      y_min = std::min(y_min, s.y[i]);
      y_max = std::max(y_max, s.y[i]);
    }
  }
  const bool empty = !(x_min <= x_max);
  if (empty) {
    x_min = spec.log_x ? 1.0 : 0.0;
    x_max = spec.log_x ? 10.0 : 1.0;
    y_min = spec.log_y ? 1.0 : 0.0;
    y_max = spec.log_y ? 10.0 : 1.0;
  }
  const Axis x = MakeAxis(x_min, x_max, spec.log_x, kLeft, plot_right);
  const Axis y = MakeAxis(y_min, y_max, spec.log_y, plot_bottom, top);

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  absl::StrAppend(
      &svg,
      absl::StrFormat(
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
          "viewBox=\"0 0 %d %d\" data-chart=\"%s\" font-family=\"DejaVu Sans, Arial, sans-serif\" "
          "font-size=\"%d\">\n",
          spec.width_px, spec.height_px, spec.width_px, spec.height_px, Escape(spec.key), kFontPx));
  absl::StrAppend(&svg, "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n");
  absl::StrAppend(
      &svg, absl::StrFormat(
                "<text class=\"title\" x=\"%.1f\" y=\"26\" text-anchor=\"middle\" font-size=\"16\" "
                "font-weight=\"bold\">%s</text>\n",
                width / 2, Escape(spec.title)));

  // Grid and ticks.
  auto axis_group = [&](const char* name, const Axis& axis, bool horizontal) {
    absl::StrAppend(&svg, absl::StrFormat("<g class=\"axis\" data-axis=\"%s\" data-scale=\"%s\">\n",
                                          name, axis.log ? "log" : "linear"));
    for (double t : axis.ticks) {
      const double p = axis.ToPixel(t);
      if (horizontal) {
        absl::StrAppend(
            &svg,
            absl::StrFormat(
                "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>"
                "<text class=\"tick\" x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n",
                p, top, p, plot_bottom, p, plot_bottom + 20, TickText(t)));
      } else {
        absl::StrAppend(
            &svg, absl::StrFormat(
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>"
                      "<text class=\"tick\" x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%s</text>\n",
                      kLeft, p, plot_right, p, kLeft - 6, p + 5, TickText(t)));
      }
    }
    if (horizontal) {
      absl::StrAppend(
          &svg,
          absl::StrFormat(
              "<text class=\"label\" x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n",
              (kLeft + plot_right) / 2, height - 18, Escape(spec.x_label)));
    } else {
      const double cy = (top + plot_bottom) / 2;
      absl::StrAppend(
          &svg, absl::StrFormat("<text class=\"label\" x=\"20\" y=\"%.1f\" text-anchor=\"middle\" "
                                "transform=\"rotate(-90 20 %.1f)\">%s</text>\n",
                                cy, cy, Escape(spec.y_label)));
    }
    absl::StrAppend(&svg, "</g>\n");
  };
  axis_group("x", x, true);
  axis_group("y", y, false);
  absl::StrAppend(
      &svg,
      absl::StrFormat("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
                      "stroke=\"#333\"/>\n",
                      kLeft, top, plot_right - kLeft, plot_bottom - top));
  if (empty) {
    absl::StrAppend(
        &svg,
        absl::StrFormat(
            "<text class=\"empty\" x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">no data</text>\n",
            (kLeft + plot_right) / 2, (top + plot_bottom) / 2));
  }

  // Series, clipped to the plot area. The clip's id is unique per chart key
  // so that several charts can share one HTML page.
  std::string clip_id = "clip-";
  for (char c : spec.key) clip_id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  absl::StrAppend(&svg,
                  absl::StrFormat("<clipPath id=\"%s\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
                                  "height=\"%.1f\"/></clipPath>\n",
                                  clip_id, kLeft, top, plot_right - kLeft, plot_bottom - top));
  for (const PlotSeries& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    absl::StrAppend(
        &svg,
        absl::StrFormat(
            "<g class=\"series\" data-series=\"%s\" data-points=\"%d\" clip-path=\"url(#%s)\">"
            "<path d=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" "
            "stroke-linejoin=\"round\"%s/>",
            Escape(s.key), n, clip_id, SeriesPath(s, x, y, plot_right - kLeft), Escape(s.color),
            DashAttribute(s)));
    if (s.markers) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!Drawable(s.x[i], spec.log_x) || !Drawable(s.y[i], spec.log_y)) continue;
        absl::StrAppend(&svg,
                        absl::StrFormat("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\"/>",
                                        x.ToPixel(s.x[i]), y.ToPixel(s.y[i]), Escape(s.color)));
      }
    }
    absl::StrAppend(&svg, "</g>\n");
  }

  // Legend: rows between the title and the plot area, so it never hides
  // data.
  if (!series.empty()) {
    absl::StrAppend(&svg, "<g class=\"legend\">\n");
    for (std::size_t i = 0; i < series.size(); ++i) {
      const double bx = std::max(kLeft, legend.x[i]);
      const double ly = kTop - 10 + kLegendRowPx * legend.row[i];
      absl::StrAppend(
          &svg,
          absl::StrFormat("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                          "stroke-width=\"3\"%s/><text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
                          bx, ly - 5, bx + 26, ly - 5, Escape(series[i].color),
                          DashAttribute(series[i]), bx + 32, ly, Escape(series[i].name)));
    }
    absl::StrAppend(&svg, "</g>\n");
  }
  absl::StrAppend(&svg, "</svg>\n");
  return svg;
}

}  // namespace gyrocomp
