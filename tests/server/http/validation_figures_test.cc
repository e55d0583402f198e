// The model card's plots of the training's validation records
// (server/http/validation_figures.h), from the stored report alone: a
// report with traces gets its figures, an old one none, broken traces an
// error naming trace and field. (Through ConsoleApi::Model:
// console_model_card_test.cc.)

#include "server/http/validation_figures.h"

#include <string>
#include <vector>

#include "core/train/fit.h"
#include "core/train/report_json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

ValidationTrace Trace(const std::string& name, int index, int points) {
  ValidationTrace t;
  t.name = name;
  t.index = index;
  t.num_samples = 4L * points;
  t.samples_per_point = 4;
  for (int j = 0; j < points; ++j) {
    t.t_s.push_back(4.0 * j + 1.5);
    t.bias_hz.push_back(10.0 + 0.001 * j);
    t.predicted_drift_hz.push_back(0.0009 * j);
    t.compensated_bias_hz.push_back(10.0 + 0.0001 * j);
  }
  for (int m = 1; m <= 64; m *= 2) {
    t.tau_s.push_back(m);
    t.adev_before_hz.push_back(0.01 * m);
    t.adev_after_hz.push_back(0.01 / m);
  }
  return t;
}

std::string ReportWithTraces() {
  FitReport r;
  r.recipe = "oe";
  r.layer_sizes = {3, 5, 1};
  r.validation_ratio = 0.2;
  r.heldout_basis = kHeldOutWhole;
  r.heldout_records = {{.name = "a.csv", .index = 0, .num_samples = 200},
                       {.name = "b.csv", .index = 1, .num_samples = 120}};
  r.validation_traces = {Trace("a.csv", 0, 50), Trace("b.csv", 1, 30)};
  return FitReportToJson(r);
}

// The data-series names of chart `key` in `svg`, in order.
std::vector<std::string> Series(const std::string& svg) {
  std::vector<std::string> out;
  const std::string tag = "data-series=\"";
  for (std::size_t at = svg.find(tag); at != std::string::npos; at = svg.find(tag, at + 1)) {
    const std::size_t start = at + tag.size();
    out.push_back(svg.substr(start, svg.find('"', start) - start));
  }
  return out;
}

TEST(ValidationFiguresTest, EveryTraceGetsItsThreeFigures) {
  GYRO_ASSERT_OK_AND_ASSIGN(nlohmann::json figures,
                            ValidationFiguresJson(nlohmann::json::parse(ReportWithTraces())));
  ASSERT_EQ(figures.size(), 2u);
  EXPECT_EQ(figures[1]["name"], "b.csv");
  EXPECT_EQ(figures[1]["index"], 1);
  EXPECT_EQ(figures[1]["points"], 30);
  EXPECT_EQ(figures[1]["samples_per_point"], 4);
  const std::string bias = figures[1]["figures"]["bias"];
  const std::string drift = figures[1]["figures"]["drift"];
  const std::string allan = figures[1]["figures"]["allan"];
  EXPECT_THAT(bias, HasSubstr("data-chart=\"trace-bias-1\""));
  EXPECT_THAT(bias, HasSubstr("data-points=\"30\""));
  EXPECT_THAT(bias, HasSubstr("means of 4 samples"));
  EXPECT_EQ(Series(bias), (std::vector<std::string>{"raw", "compensated"}));
  EXPECT_THAT(drift, HasSubstr("data-chart=\"trace-drift-1\""));
  EXPECT_EQ(Series(drift), (std::vector<std::string>{"raw-offset", "drift"}));
  EXPECT_THAT(allan, HasSubstr("data-chart=\"trace-allan-1\""));
  EXPECT_THAT(allan, HasSubstr("data-scale=\"log\""));
  EXPECT_EQ(Series(allan), (std::vector<std::string>{"before", "after"}));
}

TEST(ValidationFiguresTest, AReportWithoutTracesHasNone) {
  GYRO_ASSERT_OK_AND_ASSIGN(nlohmann::json none,
                            ValidationFiguresJson(nlohmann::json::parse(R"({"recipe":"lm"})")));
  EXPECT_TRUE(none.is_array() && none.empty());
  GYRO_ASSERT_OK_AND_ASSIGN(nlohmann::json null_report, ValidationFiguresJson(nullptr));
  EXPECT_TRUE(null_report.empty());
  nlohmann::json broken = nlohmann::json::parse(ReportWithTraces());
  broken["validation_traces"][0]["bias_hz"] = "x";
  EXPECT_THAT(
      ValidationFiguresJson(broken).status(),
      StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("validation_traces[0].bias_hz")));
}

}  // namespace
}  // namespace gyrocomp
