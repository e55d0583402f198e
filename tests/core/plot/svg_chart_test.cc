// The SVG charts of core/plot: structure (series, axes, legend), decimation
// of long series, log axes, escaping and the empty chart.

#include "core/plot/svg_chart.h"

#include <cmath>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "core/plot/report_figures.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Every opened element is closed in order (a small well-formedness check:
// no attribute value here contains '<' or '>').
bool Balanced(const std::string& svg) {
  std::vector<std::string> open;
  const std::regex tag("<(/?)([a-zA-Z]+)[^>]*?(/?)>");
  for (std::sregex_iterator it(svg.begin(), svg.end(), tag), end; it != end; ++it) {
    const std::string name = (*it)[2];
    if ((*it)[1] == "/") {
      if (open.empty() || open.back() != name) return false;
      open.pop_back();
    } else if ((*it)[3] != "/") {
      open.push_back(name);
    }
  }
  return open.empty();
}

std::string PathOf(const std::string& svg, const std::string& key) {
  const std::size_t at = svg.find("data-series=\"" + key + "\"");
  const std::size_t d = svg.find(" d=\"", at);
  return svg.substr(d + 4, svg.find('"', d + 4) - d - 4);
}

TEST(SvgChartTest, HasFrameAxesSeriesAndLegend) {
  const std::string svg = RenderSvgChart(
      {.key = "k", .title = "T", .x_label = "time t (s)", .y_label = "bias (Hz)"},
      {PlotSeries{.name = "raw bias", .key = "raw", .x = {0, 1, 2}, .y = {1, 3, 2}},
       PlotSeries{.name = "compensated", .key = "comp", .x = {0, 1, 2}, .y = {2, 2, 2}}});
  EXPECT_TRUE(Balanced(svg));
  EXPECT_THAT(svg, HasSubstr("xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_THAT(svg, HasSubstr("data-chart=\"k\""));
  EXPECT_THAT(svg, HasSubstr("data-axis=\"x\" data-scale=\"linear\""));
  EXPECT_THAT(svg, HasSubstr(">time t (s)</text>"));
  EXPECT_THAT(svg, HasSubstr(">bias (Hz)</text>"));
  EXPECT_THAT(svg, HasSubstr("data-series=\"raw\" data-points=\"3\""));
  EXPECT_THAT(svg, HasSubstr("data-series=\"comp\" data-points=\"3\""));
  EXPECT_THAT(svg, HasSubstr(">raw bias</text>"));
  EXPECT_EQ(Count(PathOf(svg, "raw"), "L"), 2);
  EXPECT_THAT(svg, Not(HasSubstr("no data")));
}

TEST(SvgChartTest, ALegendWiderThanThePlotWrapsAndMovesThePlotDown) {
  const auto frame_top = [](const std::string& svg) {
    const std::regex frame(
        "<rect x=\"88.0\" y=\"([0-9.]+)\" width=\"[0-9.]+\" height=\"[0-9.]+\" "
        "fill=\"none\"");
    std::smatch m;
    return std::regex_search(svg, m, frame) ? std::stod(m[1]) : -1.0;
  };
  std::vector<PlotSeries> two = {PlotSeries{.name = "a", .key = "a", .x = {0, 1}, .y = {0, 1}},
                                 PlotSeries{.name = "b", .key = "b", .x = {0, 1}, .y = {1, 0}}};
  EXPECT_EQ(frame_top(RenderSvgChart({.key = "k"}, two)), 64.0);  // one row
  std::vector<PlotSeries> many;
  for (int i = 0; i < 9; ++i) {
    const std::string n = std::to_string(i);
    many.push_back(PlotSeries{.name = std::string("a fairly long legend entry ").append(n),
                              .key = std::string("s").append(n),
                              .x = {0, 1},
                              .y = {0, 1.0 * i},
                              .dash = i % 2 ? "4 2" : ""});
  }
  const std::string svg = RenderSvgChart({.key = "k"}, many);
  EXPECT_TRUE(Balanced(svg));
  // 260 px per entry in a 788 px row: three per row, three rows.
  EXPECT_EQ(frame_top(svg), 64.0 + 2 * 20.0);
  std::set<std::string> rows;
  const std::string legend = svg.substr(svg.find("<g class=\"legend\">"));
  const std::regex text("<text x=\"[0-9.]+\" y=\"([0-9.]+)\">");
  for (std::sregex_iterator it(legend.begin(), legend.end(), text), end; it != end; ++it) {
    rows.insert((*it)[1]);
  }
  EXPECT_EQ(rows, (std::set<std::string>{"54.0", "74.0", "94.0"}));
  // A dashed series is dashed in the plot and in its legend sample.
  EXPECT_EQ(Count(svg, "stroke-dasharray=\"4 2\""), 2 * 4);
}

TEST(SvgChartTest, NonFiniteAndLogNonPositivePointsBreakTheLine) {
  const std::string svg =
      RenderSvgChart({.key = "k", .log_y = true},
                     {PlotSeries{.key = "s", .x = {1, 2, 3, 4, 5}, .y = {1, 2, NAN, 0.0, 5}}});
  // 1-2 is one subpath, 5 alone starts another.
  EXPECT_EQ(Count(PathOf(svg, "s"), "M"), 2);
  EXPECT_EQ(Count(PathOf(svg, "s"), "L"), 1);
  EXPECT_THAT(svg, HasSubstr("data-axis=\"y\" data-scale=\"log\""));
}

TEST(SvgChartTest, LogAxisTicksAreDecades) {
  const std::string svg =
      AllanFigureSvg("allan", "A", {{1, 0.1, 1e-3, 10}, {2, 0.2, 5e-4, 9}, {4, 40.0, 2e-4, 5}},
                     {{1, 0.1, 1e-4, 10}, {2, 0.2, 6e-5, 9}, {4, 40.0, 5e-5, 5}});
  EXPECT_TRUE(Balanced(svg));
  for (const char* tick : {">0.1</text>", ">1</text>", ">10</text>", ">100</text>", ">1e-05</text>",
                           ">0.001</text>"}) {
    EXPECT_THAT(svg, HasSubstr(tick)) << tick;
  }
  EXPECT_THAT(svg, HasSubstr("data-series=\"before\" data-points=\"3\""));
  EXPECT_THAT(svg, HasSubstr("data-series=\"after\" data-points=\"3\""));
  EXPECT_EQ(Count(svg, "<circle"), 6);
  EXPECT_THAT(svg, HasSubstr("Allan deviation (Hz)"));
  EXPECT_THAT(svg, HasSubstr("averaging time tau (s)"));
}

TEST(SvgChartTest, LongSeriesAreDrawnAsMinMaxColumnsKeepingPeaks) {
  PlotSeries s{.key = "long"};
  for (int i = 0; i < 100000; ++i) {
    s.x.push_back(i * 0.01);
    s.y.push_back(i == 54321 ? 50.0 : std::sin(i * 0.001));
  }
  const std::string svg = RenderSvgChart({.key = "k"}, {s});
  const std::string path = PathOf(svg, "long");
  // At most two points per pixel column of the ~790 px plot.
  EXPECT_LT(Count(path, "L"), 2 * 800);
  EXPECT_THAT(svg, HasSubstr("data-points=\"100000\""));
  // The spike is still the top of the y range: its tick is there.
  EXPECT_THAT(svg, HasSubstr(">50</text>"));
  EXPECT_LT(svg.size(), 60000u);
}

TEST(SvgChartTest, EscapesTextAndShowsNoDataWhenEmpty) {
  const std::string svg =
      RenderSvgChart({.key = "k", .title = "a<b & \"c\""}, {PlotSeries{.name = "x<y", .key = "e"}});
  EXPECT_TRUE(Balanced(svg));
  EXPECT_THAT(svg, HasSubstr("a&lt;b &amp; &quot;c&quot;"));
  EXPECT_THAT(svg, HasSubstr("x&lt;y"));
  EXPECT_THAT(svg, HasSubstr(">no data</text>"));
}

TEST(SvgChartTest, IsDeterministic) {
  const std::vector<double> t = {0, 1, 2, 3}, b = {1, 2, 1, 2}, c = {1, 1, 1, 1};
  EXPECT_EQ(BiasFigureSvg("b", "B", t, b, c), BiasFigureSvg("b", "B", t, b, c));
  const std::string drift = DriftFigureSvg("d", "D", t, b, c);
  EXPECT_THAT(drift, HasSubstr("data-series=\"raw-offset\""));
  EXPECT_THAT(drift, HasSubstr("data-series=\"drift\""));
}

TEST(TickTextTest, ShortestText) {
  EXPECT_EQ(TickText(0.0), "0");
  EXPECT_EQ(TickText(0.5), "0.5");
  EXPECT_EQ(TickText(0.1 + 0.2), "0.3");
  EXPECT_EQ(TickText(1e-5), "1e-05");
  EXPECT_EQ(TickText(250.0), "250");
}

}  // namespace
}  // namespace gyrocomp
