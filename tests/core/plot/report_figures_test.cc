// The Allan figure's fitted IEEE Std 952 lines: each identified term drawn
// over its fit range with its slope, named in the legend with its value, in
// Hz or deg/h; nothing drawn for a term not identified.

#include "core/plot/report_figures.h"

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

NoiseTerm Identified(double value, double tau_min_s, double tau_max_s) {
  return {.identified = true,
          .value = value,
          .relative_uncertainty = 0.05,
          .tau_min_s = tau_min_s,
          .tau_max_s = tau_max_s,
          .num_points = 4};
}

// A curve with white noise (N = 0.02 Hz·√s) down to tau 100 s, then a rate
// random walk; fitted as N on 1..64 s and K on 128..1024 s, B and R not
// identified.
struct Example {
  std::vector<AllanPoint> before, after;
  NoiseCoefficients fit_before, fit_after;
};

Example MakeExample() {
  Example e;
  for (double tau = 1.0; tau <= 1024.0; tau *= 2.0) {
    e.before.push_back({.tau_s = tau, .adev_hz = 0.02 / std::sqrt(tau) + 1e-4 * std::sqrt(tau)});
    e.after.push_back({.tau_s = tau, .adev_hz = 0.01 / std::sqrt(tau)});
  }
  e.fit_before.angle_random_walk = Identified(0.02, 1.0, 64.0);
  e.fit_before.rate_random_walk = Identified(1e-4 * std::sqrt(3.0), 128.0, 1024.0);
  e.fit_before.bias_instability.value = 1e-6;  // fitted, not identified: no line
  e.fit_after.angle_random_walk = Identified(0.01, 1.0, 1024.0);
  return e;
}

// data-series keys of the figure, in order.
std::vector<std::string> SeriesKeys(const std::string& svg) {
  std::vector<std::string> keys;
  const std::regex key("data-series=\"([^\"]+)\"");
  for (std::sregex_iterator it(svg.begin(), svg.end(), key), end; it != end; ++it) {
    keys.push_back((*it)[1]);
  }
  return keys;
}

// The <g> of one series.
std::string SeriesGroup(const std::string& svg, const std::string& key) {
  const std::size_t at = svg.find("data-series=\"" + key + "\"");
  if (at == std::string::npos) return "";
  return svg.substr(at, svg.find("</g>", at) - at);
}

// The (x, y) pixels of a series' path "Mx yLx y...".
std::vector<std::pair<double, double>> PathPoints(const std::string& group) {
  std::vector<std::pair<double, double>> points;
  const std::size_t d = group.find(" d=\"");
  const std::string path = group.substr(d + 4, group.find('"', d + 4) - d - 4);
  const std::regex point("[ML](-?[0-9.]+) (-?[0-9.]+)");
  for (std::sregex_iterator it(path.begin(), path.end(), point), end; it != end; ++it) {
    points.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  }
  return points;
}

TEST(FittedTermLineTest, EachTermHasItsSlopeOverItsFitRange) {
  NoiseCoefficients c;
  c.angle_random_walk = Identified(2.0, 1.0, 100.0);
  c.bias_instability = Identified(3.0, 10.0, 1000.0);
  c.rate_random_walk = Identified(0.5, 30.0, 300.0);
  c.rate_ramp = Identified(0.25, 100.0, 400.0);

  const std::vector<AllanPoint> n = FittedTermLine(c, &NoiseCoefficients::angle_random_walk);
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(n[0].tau_s, 1.0);
  EXPECT_EQ(n[1].tau_s, 100.0);
  EXPECT_DOUBLE_EQ(n[0].adev_hz, 2.0);  // N / sqrt(tau)
  EXPECT_DOUBLE_EQ(n[1].adev_hz, 0.2);

  const std::vector<AllanPoint> b = FittedTermLine(c, &NoiseCoefficients::bias_instability);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_DOUBLE_EQ(b[0].adev_hz, kFlickerFloorFactor * 3.0);  // flat
  EXPECT_DOUBLE_EQ(b[1].adev_hz, kFlickerFloorFactor * 3.0);
  EXPECT_EQ(b[0].tau_s, 10.0);
  EXPECT_EQ(b[1].tau_s, 1000.0);

  const std::vector<AllanPoint> k = FittedTermLine(c, &NoiseCoefficients::rate_random_walk);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_DOUBLE_EQ(k[0].adev_hz, 0.5 * std::sqrt(30.0 / 3.0));  // K sqrt(tau / 3)
  EXPECT_DOUBLE_EQ(k[1].adev_hz, 0.5 * std::sqrt(300.0 / 3.0));

  const std::vector<AllanPoint> r = FittedTermLine(c, &NoiseCoefficients::rate_ramp);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0].adev_hz, 0.25 * 100.0 / std::sqrt(2.0));  // R tau / sqrt 2
  EXPECT_DOUBLE_EQ(r[1].adev_hz, 0.25 * 400.0 / std::sqrt(2.0));

  c.rate_ramp.identified = false;
  EXPECT_TRUE(FittedTermLine(c, &NoiseCoefficients::rate_ramp).empty());
  EXPECT_TRUE(FittedTermLine(NoiseCoefficients{}, &NoiseCoefficients::angle_random_walk).empty());
}

TEST(AllanFigureTest, DrawsTheIdentifiedTermsAsDashedLinesNamedInTheLegend) {
  const Example e = MakeExample();
  const std::string svg = AllanFigureSvg("allan", "A", e.before, e.after,
                                         {.fit_before = &e.fit_before, .fit_after = &e.fit_after});
  EXPECT_EQ(SeriesKeys(svg), (std::vector<std::string>{"before", "after", "fit-before-N",
                                                       "fit-before-K", "fit-after-N"}));
  for (const char* key : {"fit-before-N", "fit-before-K", "fit-after-N"}) {
    const std::string group = SeriesGroup(svg, key);
    EXPECT_THAT(group, HasSubstr("data-points=\"2\"")) << key;
    EXPECT_THAT(group, HasSubstr("stroke-dasharray=")) << key;
    EXPECT_THAT(group, Not(HasSubstr("<circle"))) << key;
  }
  EXPECT_THAT(SeriesGroup(svg, "fit-before-N"), HasSubstr("stroke=\"#e69f00\""));
  EXPECT_THAT(SeriesGroup(svg, "fit-after-N"), HasSubstr("stroke=\"#0072b2\""));
  EXPECT_THAT(SeriesGroup(svg, "before"), Not(HasSubstr("stroke-dasharray")));

  // On log-log axes the N line falls one decade per two decades of tau: its
  // pixel slope is -1/2 of the axes' decade ratio, the K line's +1/2.
  const auto slope = [&](const std::string& key) {
    const std::vector<std::pair<double, double>> p = PathPoints(SeriesGroup(svg, key));
    EXPECT_EQ(p.size(), 2u) << key;
    return (p[1].second - p[0].second) / (p[1].first - p[0].first);
  };
  const double n_slope = slope("fit-before-N");
  EXPECT_GT(n_slope, 0.0);  // pixel y grows downwards: a falling line
  EXPECT_NEAR(slope("fit-before-K"), -n_slope, 0.02 * n_slope);
  EXPECT_NEAR(slope("fit-after-N"), n_slope, 0.02 * n_slope);

  // Legend: the two curves and one entry per line with its value and unit.
  EXPECT_THAT(svg, HasSubstr(">N before: 0.02 Hz\u00b7\u221as</text>"));
  EXPECT_THAT(svg, HasSubstr(">K before: 0.000173 Hz/\u221as</text>"));
  EXPECT_THAT(svg, HasSubstr(">N after: 0.01 Hz\u00b7\u221as</text>"));
  EXPECT_THAT(svg, HasSubstr(">Allan deviation (Hz)</text>"));
}

TEST(AllanFigureTest, InDegreesPerHourWithAScaleFactor) {
  const Example e = MakeExample();
  // 0.5 arcsec per pulse: S = 2 Hz per deg/h.
  const ScaleFactor scale = *ScaleFactor::FromArcsecPerPulse(0.5);
  const std::string hz = AllanFigureSvg("allan", "A", e.before, e.after,
                                        {.fit_before = &e.fit_before, .fit_after = &e.fit_after});
  const std::string deg =
      AllanFigureSvg("allan", "A", e.before, e.after,
                     {.fit_before = &e.fit_before, .fit_after = &e.fit_after, .scale = scale});
  EXPECT_THAT(deg, HasSubstr(">Allan deviation (\u00b0/h)</text>"));
  // N = 0.02 Hz·√s / (60 · 2) = 1.667e-4 °/√h; K = 60 · 1.732e-4 / 2 °/h/√h.
  EXPECT_THAT(deg, HasSubstr(">N before: 0.000167 \u00b0/\u221ah</text>"));
  EXPECT_THAT(deg, HasSubstr(">K before: 0.0052 \u00b0/h/\u221ah</text>"));
  // Dividing every value by S = 2 moves the curves, not their shape: the
  // log axis shifts by log10(2), so the decade ticks change but the series
  // keep their keys and point counts.
  EXPECT_EQ(SeriesKeys(deg), SeriesKeys(hz));
  EXPECT_NE(deg, hz);
}

TEST(AllanFigureTest, WithoutFitsOnlyTheTwoCurves) {
  const Example e = MakeExample();
  const std::string plain = AllanFigureSvg("allan", "A", e.before, e.after);
  EXPECT_EQ(SeriesKeys(plain), (std::vector<std::string>{"before", "after"}));
  EXPECT_THAT(plain, Not(HasSubstr("stroke-dasharray")));
  // Fits where nothing was identified draw nothing either.
  const NoiseCoefficients none;
  EXPECT_EQ(
      AllanFigureSvg("allan", "A", e.before, e.after, {.fit_before = &none, .fit_after = &none}),
      plain);
}

}  // namespace
}  // namespace gyrocomp
