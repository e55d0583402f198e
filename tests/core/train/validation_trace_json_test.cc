// The report's "validation_traces" (core/train/validation_trace_json.h):
// written and read back they are the same doubles; a report without traces
// keeps its old key set; bad traces are refused naming trace and field.

#include "core/train/validation_trace_json.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/train/report_json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

ValidationTrace Trace(const std::string& name, int index) {
  ValidationTrace t;
  t.name = name;
  t.index = index;
  t.num_samples = 3600;
  t.samples_per_point = 15;
  for (int j = 0; j < 240; ++j) {
    t.t_s.push_back(RoundForTrace(7.0 + 15.0 * j));
    t.bias_hz.push_back(RoundForTrace(12.3 + 0.01 * std::sin(0.1 * j + index)));
    t.predicted_drift_hz.push_back(RoundForTrace(-1e-5 * j / 3.0));
    t.compensated_bias_hz.push_back(RoundForTrace(t.bias_hz.back() - t.predicted_drift_hz.back()));
  }
  for (int m = 1; m <= 1024; m *= 2) {
    t.tau_s.push_back(m);
    t.adev_before_hz.push_back(RoundForTrace(0.01 / std::sqrt(m) + 1e-4 * m / 7.0));
    t.adev_after_hz.push_back(RoundForTrace(0.01 / std::sqrt(m) + 1e-6 * m / 7.0));
  }
  return t;
}

void ExpectSame(const ValidationTrace& a, const ValidationTrace& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.num_samples, b.num_samples);
  EXPECT_EQ(a.samples_per_point, b.samples_per_point);
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.bias_hz, b.bias_hz);
  EXPECT_EQ(a.compensated_bias_hz, b.compensated_bias_hz);
  EXPECT_EQ(a.predicted_drift_hz, b.predicted_drift_hz);
  EXPECT_EQ(a.tau_s, b.tau_s);
  EXPECT_EQ(a.adev_before_hz, b.adev_before_hz);
  EXPECT_EQ(a.adev_after_hz, b.adev_after_hz);
}

FitReport ReportWithTraces() {
  FitReport r;
  r.recipe = "oe";
  r.heldout_basis = kHeldOutWhole;
  r.heldout_records = {{.name = "a.csv", .index = 0, .num_samples = 3600},
                       {.name = "b.csv", .index = 1, .num_samples = 3600}};
  r.validation_traces = {Trace("a.csv", 0), Trace("b.csv", 1)};
  return r;
}

TEST(ValidationTraceJsonTest, TheStoredReportReadsBackBitForBit) {
  const FitReport r = ReportWithTraces();
  const nlohmann::json j = nlohmann::json::parse(FitReportToJson(r));
  ASSERT_TRUE(j.contains("validation_traces"));
  absl::StatusOr<std::vector<ValidationTrace>> back =
      ValidationTracesFromJson(j["validation_traces"]);
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->size(), 2u);
  for (std::size_t k = 0; k < back->size(); ++k) ExpectSame((*back)[k], r.validation_traces[k]);
  // Seven significant digits: the text holds the short form, not 17 digits.
  EXPECT_THAT(j["validation_traces"][0]["t_s"].dump(), HasSubstr("22.0"));
  EXPECT_THAT(j["validation_traces"][0]["adev_before_hz"].dump(),
              ::testing::Not(HasSubstr("00000000")));
}

TEST(ValidationTraceJsonTest, AReportWithoutTracesHasNoKey) {
  FitReport r = ReportWithTraces();
  r.validation_traces.clear();
  EXPECT_FALSE(nlohmann::json::parse(FitReportToJson(r)).contains("validation_traces"));
}

TEST(ValidationTraceJsonTest, BadTracesAreRefusedNamingTraceAndField) {
  nlohmann::json j = ValidationTracesToJson({Trace("a.csv", 0), Trace("b.csv", 1)});
  nlohmann::json shorter = j;
  shorter[1]["compensated_bias_hz"].erase(0);
  EXPECT_THAT(ValidationTracesFromJson(shorter).status(),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       HasSubstr("validation_traces[1].compensated_bias_hz: 239 entries")));
  nlohmann::json text = j;
  text[0]["tau_s"][3] = "x";
  EXPECT_THAT(ValidationTracesFromJson(text).status(),
              StatusIs(absl::StatusCode::kInvalidArgument,
                       HasSubstr("validation_traces[0].tau_s: entry 3 is not a finite number")));
  nlohmann::json missing = j;
  missing[0].erase("index");
  EXPECT_THAT(ValidationTracesFromJson(missing).status(),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("[0].index")));
  EXPECT_THAT(ValidationTracesFromJson(nlohmann::json::object()).status(),
              StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(ValidationTracesFromJson(nlohmann::json::array({1})).status(),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("[0]: not an object")));
}

}  // namespace
}  // namespace gyrocomp
