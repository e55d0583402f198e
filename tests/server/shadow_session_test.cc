// Shadowed Compensate sessions without gRPC: the shadow selector's errors,
// answers bit-identical with and without a shadow, and the comparison the
// ShadowRecorder writes to the registry.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/metrics/statistics.h"
#include "registry/sqlite_registry.h"
#include "server/engine/engine.h"
#include "tests/server/test_server.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;
using ::testing::SizeIs;

constexpr char kSerial[] = "GYRO-SHADOW";

std::int64_t Put(ModelRegistry& registry, std::uint64_t seed, double sample_period_s = 1.0) {
  return testing::PutRandomModel(registry, kSerial, seed, sample_period_s);
}

struct Output {
  std::vector<double> compensated;
  std::vector<double> drift;
  std::vector<std::uint32_t> flags;
};

// Runs `records` through `session` in batches of `batch` samples.
Output RunStream(CompensationSession& session, const std::vector<Record>& records,
                 std::size_t batch) {
  Output out;
  for (std::size_t r = 0; r < records.size(); ++r) {
    const Record& rec = records[r];
    for (std::size_t at = 0; at < rec.size(); at += batch) {
      const std::size_t n = std::min(batch, rec.size() - at);
      SampleBatchView view;
      view.record_index = static_cast<std::uint32_t>(r);
      view.t_s = std::span<const double>(rec.t_s).subspan(at, n);
      view.bias_hz = std::span<const double>(rec.bias_hz).subspan(at, n);
      view.intensity_v = std::span<const double>(rec.intensity_v).subspan(at, n);
      const std::size_t base = out.compensated.size();
      out.compensated.resize(base + n);
      out.drift.resize(base + n);
      out.flags.resize(base + n);
      EXPECT_THAT(session.Process(view, {out.compensated.data() + base, n},
                                  {out.drift.data() + base, n}, {out.flags.data() + base, n}),
                  IsOk());
    }
  }
  return out;
}

// The comparison's std: 1/n, not StdDev's 1/(n-1).
double PopulationStd(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  return StdDev(v) * std::sqrt((n - 1.0) / n);
}

class ShadowSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto registry = OpenSqliteRegistry(dir_.File("r.db"));
    ASSERT_THAT(registry, IsOk());
    ASSERT_EQ(Put(**registry, 1), 1);
    ASSERT_EQ(Put(**registry, 2), 2);
    ASSERT_EQ(Put(**registry, 3, /*sample_period_s=*/2.0), 3);
    ASSERT_THAT((*registry)->SetAlias(kSerial, "production", 1, std::nullopt, "t"), IsOk());
    ASSERT_THAT((*registry)->SetAlias(kSerial, "candidate", 2, std::nullopt, "t"), IsOk());
    EngineOptions options;
    options.shadow_flush_samples = 100;
    engine_ = std::make_unique<Engine>(*std::move(registry), options);
    records_ = testing::SimRecords(kSerial, 2, 5, 400.0);
  }

  testing::TempDir dir_;
  std::unique_ptr<Engine> engine_;
  std::vector<Record> records_;
};

TEST_F(ShadowSessionTest, ShadowSelectorErrors) {
  const VersionSelection production = VersionSelection::Alias("production");
  EXPECT_THAT(
      engine_->OpenCompensation(kSerial, production, false, VersionSelection::Alias("nosuchalias")),
      StatusIs(absl::StatusCode::kNotFound, HasSubstr("nosuchalias")));
  EXPECT_THAT(engine_->OpenCompensation(kSerial, production, false, VersionSelection::Version(9)),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("shadow")));
  EXPECT_THAT(engine_->OpenCompensation(kSerial, production, false, VersionSelection::Version(1)),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("another version")));
  EXPECT_THAT(engine_->OpenCompensation(kSerial, production, false, VersionSelection::Version(3)),
              StatusIs(absl::StatusCode::kFailedPrecondition, HasSubstr("sample period")));
}

TEST_F(ShadowSessionTest, AnswersAreBitIdenticalWithAShadow) {
  GYRO_ASSERT_OK_AND_ASSIGN(
      auto plain, engine_->OpenCompensation(kSerial, VersionSelection::Alias("production")));
  GYRO_ASSERT_OK_AND_ASSIGN(
      auto shadowed, engine_->OpenCompensation(kSerial, VersionSelection::Alias("production"),
                                               false, VersionSelection::Alias("candidate")));
  ASSERT_NE(shadowed->shadow(), nullptr);
  EXPECT_EQ(shadowed->shadow()->version(), 2);
  EXPECT_EQ(shadowed->shadow()->resolved_from(), "alias candidate");
  const Output a = RunStream(*plain, records_, 97);
  const Output b = RunStream(*shadowed, records_, 300);
  ASSERT_EQ(a.compensated.size(), b.compensated.size());
  EXPECT_EQ(std::memcmp(a.compensated.data(), b.compensated.data(),
                        a.compensated.size() * sizeof(double)),
            0);
  EXPECT_EQ(std::memcmp(a.drift.data(), b.drift.data(), a.drift.size() * sizeof(double)), 0);
  EXPECT_EQ(a.flags, b.flags);
}

// The recorded comparison is the primary's and the shadow's own series:
// std over every sample equals that of a stream run on each version alone.
TEST_F(ShadowSessionTest, RecordsBothSeriesInTheRegistry) {
  GYRO_ASSERT_OK_AND_ASSIGN(auto primary_alone,
                            engine_->OpenCompensation(kSerial, VersionSelection::Version(1)));
  GYRO_ASSERT_OK_AND_ASSIGN(auto shadow_alone,
                            engine_->OpenCompensation(kSerial, VersionSelection::Version(2)));
  const Output p = RunStream(*primary_alone, records_, 128);
  const Output s = RunStream(*shadow_alone, records_, 128);
  {
    GYRO_ASSERT_OK_AND_ASSIGN(
        auto shadowed, engine_->OpenCompensation(kSerial, VersionSelection::Version(1), false,
                                                 VersionSelection::Alias("candidate")));
    RunStream(*shadowed, records_, 64);
  }  // the rest is handed over at destruction
  GYRO_ASSERT_OK_AND_ASSIGN(auto list, engine_->shadows().List(kSerial));
  ASSERT_THAT(list, SizeIs(1));
  const ShadowComparison& c = list[0];
  EXPECT_EQ(c.primary_version, 1);
  EXPECT_EQ(c.shadow_version, 2);
  EXPECT_EQ(c.sample_period_s, 1.0);
  EXPECT_EQ(c.sums.samples, static_cast<std::int64_t>(p.compensated.size()));
  const ComparisonSummary summary = Summarize(c.sums, c.sample_period_s);
  EXPECT_NEAR(summary.primary_std_hz, PopulationStd(p.compensated),
              1e-9 * PopulationStd(p.compensated));
  EXPECT_NEAR(summary.shadow_std_hz, PopulationStd(s.compensated),
              1e-9 * PopulationStd(s.compensated));
  std::int64_t shadow_flagged = 0;
  for (std::uint32_t f : s.flags) shadow_flagged += f != 0 ? 1 : 0;
  EXPECT_EQ(c.sums.shadow.flagged, shadow_flagged);
  ASSERT_FALSE(summary.allan.empty());
  EXPECT_EQ(summary.allan[0].averaging_factor, 1);
  // Differences within each of the two records.
  EXPECT_EQ(summary.allan[0].num_diffs, static_cast<std::int64_t>(p.compensated.size()) - 2);
}

}  // namespace
}  // namespace gyrocomp
