// ReportHeldoutRatio (server/http/report_ratio.h): the top-level
// validation_ratio of a stored report, wherever it stands, and nothing for
// a report without a number there.

#include "server/http/report_ratio.h"

#include "core/train/report_json.h"
#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

TEST(ReportRatioTest, ReadsTheRatioOfAStoredReport) {
  FitReport r;
  r.validation_ratio = 0.0251;
  r.heldout_basis = kHeldOutTails;
  r.heldout_records = {{.name = "a.csv", .index = 0, .num_samples = 3, .ratio = 0.9}};
  r.validation_traces = {ValidationTrace{.name = "a.csv",
                                         .index = 0,
                                         .num_samples = 3,
                                         .samples_per_point = 1,
                                         .t_s = {0, 1, 2},
                                         .bias_hz = {1, 2, 3},
                                         .compensated_bias_hz = {1, 1, 1},
                                         .predicted_drift_hz = {0, 1, 2},
                                         .tau_s = {1},
                                         .adev_before_hz = {0.5},
                                         .adev_after_hz = {0.1}}};
  EXPECT_EQ(ReportHeldoutRatio(FitReportToJson(r)), 0.0251);
}

TEST(ReportRatioTest, OnlyTheTopLevelNumberCounts) {
  EXPECT_EQ(ReportHeldoutRatio(R"({"a":{"validation_ratio":2},"validation_ratio":0.5})"), 0.5);
  EXPECT_EQ(ReportHeldoutRatio(R"({"validation_traces":[{"t_s":[1]}],"validation_ratio":1})"), 1.0);
  EXPECT_EQ(ReportHeldoutRatio(R"({"x":[{"validation_ratio":3}],"validation_ratio":-0.25})"),
            -0.25);
  EXPECT_EQ(ReportHeldoutRatio(R"({"validation_ratio":"0.5"})"), std::nullopt);
  EXPECT_EQ(ReportHeldoutRatio(R"({"validation_ratio":[0.5]})"), std::nullopt);
  EXPECT_EQ(ReportHeldoutRatio(R"({"validation_ratio":null})"), std::nullopt);
  EXPECT_EQ(ReportHeldoutRatio(R"({"recipe":"lm"})"), std::nullopt);
  EXPECT_EQ(ReportHeldoutRatio(R"([0.5])"), std::nullopt);
  EXPECT_EQ(ReportHeldoutRatio("0.5"), std::nullopt);
  EXPECT_EQ(ReportHeldoutRatio(""), std::nullopt);
  EXPECT_EQ(ReportHeldoutRatio("{}"), std::nullopt);
  EXPECT_EQ(ReportHeldoutRatio(R"({"recipe":)"), std::nullopt);
}

}  // namespace
}  // namespace gyrocomp
