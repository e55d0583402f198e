// ValidationTrace (core/train/validation_trace.h): the block-mean
// decimation, its bounds and the rounding the report stores.

#include "core/train/validation_trace.h"

#include <cmath>
#include <limits>
#include <vector>

#include "gtest/gtest.h"

namespace gyrocomp {
namespace {

std::vector<double> Ramp(std::size_t n, double start, double step) {
  std::vector<double> v(n);
  for (std::size_t t = 0; t < n; ++t) v[t] = start + step * static_cast<double>(t);
  return v;
}

// One record of n samples, scored among `scored` records, as trace `index`.
std::vector<ValidationTrace> Keep(std::size_t n, std::size_t scored = 1, std::size_t index = 0,
                                  const RecordScore& score = {}) {
  const std::vector<double> t = Ramp(n, 0.0, 1.0), b = Ramp(n, 10.0, 0.001),
                            d = Ramp(n, 0.0, 0.0005);
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = b[i] - d[i];
  std::vector<ValidationTrace> traces;
  KeepValidationTrace(index, scored, "r.csv", t, b, c, d, score, &traces);
  return traces;
}

TEST(ValidationTraceTest, PointsPerRecordShareTheBudget) {
  EXPECT_EQ(TracePointsPerRecord(0), kMaxTracePointsPerRecord);
  EXPECT_EQ(TracePointsPerRecord(1), 250);
  EXPECT_EQ(TracePointsPerRecord(4), 250);
  EXPECT_EQ(TracePointsPerRecord(5), 200);
  EXPECT_EQ(TracePointsPerRecord(8), 125);
  EXPECT_EQ(TracePointsPerRecord(100), 125);  // only kMaxTracedRecords are traced
  for (std::size_t r = 0; r <= 20; ++r) {
    const std::size_t traced = std::min<std::size_t>(r, kMaxTracedRecords);
    EXPECT_LE(static_cast<int>(traced) * TracePointsPerRecord(r), kTracePointBudget) << r;
  }
}

TEST(ValidationTraceTest, BlockMeansStayWithinTheBoundsAndKeepEverySample) {
  for (std::size_t n : {1u, 2u, 249u, 250u, 251u, 1000u, 1001u, 28800u}) {
    for (std::size_t scored : {1u, 5u, 8u}) {
      const std::vector<ValidationTrace> traces = Keep(n, scored);
      ASSERT_EQ(traces.size(), 1u);
      const ValidationTrace& tr = traces.front();
      const auto max_points = static_cast<std::size_t>(TracePointsPerRecord(scored));
      const auto k = static_cast<std::size_t>(tr.samples_per_point);
      EXPECT_EQ(k, std::max<std::size_t>(1, (n + max_points - 1) / max_points)) << n;
      EXPECT_EQ(tr.num_samples, static_cast<long>(n));
      EXPECT_LE(tr.t_s.size(), max_points) << n;
      EXPECT_EQ(tr.t_s.size(), (n + k - 1) / k) << n;  // every sample is in one block
      EXPECT_EQ(tr.bias_hz.size(), tr.t_s.size());
      EXPECT_EQ(tr.compensated_bias_hz.size(), tr.t_s.size());
      EXPECT_EQ(tr.predicted_drift_hz.size(), tr.t_s.size());
    }
  }
}

TEST(ValidationTraceTest, EachPointIsItsBlocksMeanRounded) {
  // 1001 samples, 250 points at most: blocks of 5, the last one of 1.
  const std::vector<ValidationTrace> traces = Keep(1001);
  const ValidationTrace& tr = traces.front();
  ASSERT_EQ(tr.samples_per_point, 5);
  ASSERT_EQ(tr.t_s.size(), 201u);
  const std::vector<double> b = Ramp(1001, 10.0, 0.001);
  for (std::size_t j = 0; j < tr.t_s.size(); ++j) {
    const std::size_t start = 5 * j, end = std::min<std::size_t>(1001, start + 5);
    double t_sum = 0.0, b_sum = 0.0;
    for (std::size_t i = start; i < end; ++i) {
      t_sum += static_cast<double>(i);
      b_sum += b[i];
    }
    const auto count = static_cast<double>(end - start);
    EXPECT_EQ(tr.t_s[j], RoundForTrace(t_sum / count)) << j;
    EXPECT_EQ(tr.bias_hz[j], RoundForTrace(b_sum / count)) << j;
  }
  EXPECT_EQ(tr.t_s.back(), 1000.0);  // the partial last block: sample 1000 alone
}

TEST(ValidationTraceTest, OnlyTheFirstRecordsAreTracedAndNullKeepsNothing) {
  EXPECT_EQ(Keep(100, 10, kMaxTracedRecords - 1).size(), 1u);
  EXPECT_TRUE(Keep(100, 10, kMaxTracedRecords).empty());
  const std::vector<double> v = Ramp(10, 0.0, 1.0);
  KeepValidationTrace(0, 1, "r", v, v, v, v, {}, nullptr);  // no crash, nothing kept
}

TEST(ValidationTraceTest, AllanCurvesAreTheScoresRounded) {
  RecordScore score;
  score.adev_before = {{1, 1.0, 0.123456789, 99}, {2, 2.0, 0.0987654321, 97}};
  score.adev_after = {{1, 1.0, 0.0123456789, 99}, {2, 2.0, 0.00987654321, 97}};
  const ValidationTrace tr = Keep(100, 1, 0, score).front();
  EXPECT_EQ(tr.tau_s, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(tr.adev_before_hz, (std::vector<double>{0.1234568, 0.09876543}));
  EXPECT_EQ(tr.adev_after_hz, (std::vector<double>{0.01234568, 0.009876543}));
}

TEST(ValidationTraceTest, RoundingKeepsSevenSignificantDigits) {
  EXPECT_EQ(RoundForTrace(1.23456789), 1.234568);
  EXPECT_EQ(RoundForTrace(-0.000123456789), -0.0001234568);
  EXPECT_EQ(RoundForTrace(28800.123456), 28800.12);
  EXPECT_EQ(RoundForTrace(0.0), 0.0);
  EXPECT_EQ(RoundForTrace(RoundForTrace(3.14159265)), RoundForTrace(3.14159265));
  EXPECT_TRUE(std::isnan(RoundForTrace(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(RoundForTrace(std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace gyrocomp
