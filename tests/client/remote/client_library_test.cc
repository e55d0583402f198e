// The client library's parts that need no server: selectors, options, batch
// splitting, status conversion, retry pauses and the LocalCompensator.

#include <bit>
#include <cmath>
#include <fstream>
#include <random>

#include "client/call_runner.h"
#include "client/client_options.h"
#include "client/grpc_status.h"
#include "client/model_selector.h"
#include "core/live/live_score.h"
#include "core/model/compensator.h"
#include "core/model/export_file.h"
#include "core/model/model_codec.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "local/local_compensator.h"
#include "local/sample_batch.h"
#include "sim/fixtures/models.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;
using ::testing::HasSubstr;

TEST(ModelSelectorTest, ParsesVersionsAliasesAndLatest) {
  GYRO_ASSERT_OK_AND_ASSIGN(ModelSelector v, ParseModelSelector("3"));
  EXPECT_EQ(v, ModelSelector::Version(3));
  GYRO_ASSERT_OK_AND_ASSIGN(ModelSelector v3, ParseModelSelector("v12"));
  EXPECT_EQ(v3, ModelSelector::Version(12));
  GYRO_ASSERT_OK_AND_ASSIGN(ModelSelector latest, ParseModelSelector("latest"));
  EXPECT_EQ(latest.kind(), ModelSelector::Kind::kLatest);
  GYRO_ASSERT_OK_AND_ASSIGN(ModelSelector alias, ParseModelSelector("candidate"));
  EXPECT_EQ(alias, ModelSelector::Alias("candidate"));
  GYRO_ASSERT_OK_AND_ASSIGN(ModelSelector vword, ParseModelSelector("validated"));
  EXPECT_EQ(vword, ModelSelector::Alias("validated"));
  EXPECT_EQ(ModelSelector().ToString(), "alias production");
  EXPECT_EQ(ModelSelector::Version(4).ToString(), "version 4");
  EXPECT_THAT(ParseModelSelector(""), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(ParseModelSelector("0"), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(ParseModelSelector("-2"), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(ParseModelSelector("99999999999999999999"),
              StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(ClientOptionsTest, ValidationNamesTheField) {
  ClientOptions o;
  EXPECT_THAT(ValidateClientOptions(o),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("address")));
  o.addresses = {"127.0.0.1:1"};
  EXPECT_THAT(ValidateClientOptions(o), IsOk());
  ClientOptions bad = o;
  bad.retry.jitter = 1.0;
  EXPECT_THAT(ValidateClientOptions(bad),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("jitter")));
  bad = o;
  bad.retry.max_attempts = 0;
  EXPECT_THAT(ValidateClientOptions(bad), StatusIs(absl::StatusCode::kInvalidArgument));
  bad = o;
  bad.use_tls = true;
  bad.tls_client_cert_pem = "-----BEGIN CERTIFICATE-----";
  EXPECT_THAT(ValidateClientOptions(bad),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("go together")));
  bad = o;
  bad.tls_root_certs_pem = "-----BEGIN CERTIFICATE-----";
  EXPECT_THAT(ValidateClientOptions(bad),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("use_tls")));
  bad = o;
  bad.call_deadline = absl::ZeroDuration();
  EXPECT_THAT(ValidateClientOptions(bad), StatusIs(absl::StatusCode::kInvalidArgument));
}

TEST(ClientOptionsTest, LoadTlsFilesReportsMissingAndMalformedFiles) {
  testing::TempDir dir;
  ClientOptions o;
  EXPECT_THAT(LoadTlsFiles(dir.File("none.pem"), "", "", &o),
              StatusIs(absl::StatusCode::kNotFound));
  EXPECT_FALSE(o.use_tls);  // unchanged on failure
  std::ofstream(dir.File("junk.pem")) << "not a certificate\n";
  EXPECT_THAT(LoadTlsFiles(dir.File("junk.pem"), "", "", &o),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("no PEM")));
  EXPECT_THAT(LoadTlsFiles("", dir.File("c.pem"), "", &o),
              StatusIs(absl::StatusCode::kInvalidArgument));
  std::ofstream(dir.File("ca.pem"))
      << "-----BEGIN CERTIFICATE-----\nAAAA\n-----END CERTIFICATE-----\n";
  ASSERT_THAT(LoadTlsFiles(dir.File("ca.pem"), "", "", &o), IsOk());
  EXPECT_TRUE(o.use_tls);
  EXPECT_THAT(o.tls_root_certs_pem, HasSubstr("BEGIN CERTIFICATE"));
}

TEST(SampleBatchTest, SplitRecordKeepsOrderChannelsAndName) {
  Record r = testing::SmoothRecord(250);
  r.name = "run-1";
  r.temperature_c.assign(250, 30.0);
  const std::vector<SampleBatch> batches = SplitRecord(r, 4, 100);
  ASSERT_EQ(batches.size(), 3u);
  EXPECT_EQ(batches[0].size(), 100u);
  EXPECT_EQ(batches[2].size(), 50u);
  EXPECT_EQ(batches[0].record_name, "run-1");
  EXPECT_EQ(batches[1].record_name, "");
  for (const SampleBatch& b : batches) {
    EXPECT_EQ(b.record_index, 4u);
    EXPECT_EQ(b.temperature_c.size(), b.size());
    EXPECT_TRUE(b.current_ma.empty());
  }
  EXPECT_EQ(batches[1].t_s.front(), r.t_s[100]);
  EXPECT_EQ(batches[2].bias_hz.back(), r.bias_hz.back());
  EXPECT_TRUE(SplitRecord(Record{}, 0, 10).empty());
}

TEST(GrpcStatusTest, KeepsCodeAndMessage) {
  EXPECT_THAT(FromGrpcStatus(grpc::Status::OK), IsOk());
  const absl::Status s = FromGrpcStatus(
      grpc::Status(grpc::StatusCode::FAILED_PRECONDITION, "alias production points at 4, not 3"));
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(s.message(), "alias production points at 4, not 3");
  EXPECT_EQ(FromGrpcStatus(grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "x")).code(),
            absl::StatusCode::kUnauthenticated);
}

TEST(RetryPauseTest, GrowsGeometricallyUpToTheCap) {
  RetryPolicy p;
  p.jitter = 0.0;
  std::mt19937_64 rng(1);
  EXPECT_EQ(RetryPause(p, 1, rng), absl::Milliseconds(250));
  EXPECT_EQ(RetryPause(p, 2, rng), absl::Milliseconds(500));
  EXPECT_EQ(RetryPause(p, 4, rng), absl::Seconds(2));
  EXPECT_EQ(RetryPause(p, 10, rng), absl::Seconds(5));
  p.jitter = 0.2;
  for (int k = 0; k < 100; ++k) {
    const absl::Duration d = RetryPause(p, 1, rng);
    EXPECT_GE(d, absl::Milliseconds(200));
    EXPECT_LE(d, absl::Milliseconds(300));
  }
}

void ExpectBitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i]))
        << "sample " << i;
  }
}

ExportedModel Exported(const Model& m) {
  ExportedModel e;
  e.serial = m.serial;
  e.version = 7;
  e.recipe = m.recipe;
  e.station = "bench-1";
  e.parent_version = 6;
  e.created_at = absl::FromUnixSeconds(1700000000);
  e.model_bytes = EncodeModel(m);
  return e;
}

TEST(LocalCompensatorTest, LoadsExportFilesAndMatchesTheCoreCompensator) {
  const Model model = testing::RandomModel({5}, 2, 11);
  testing::TempDir dir;
  const std::string path = dir.File("m.gyroexp");
  std::ofstream(path, std::ios::binary) << EncodeExportFile(Exported(model));
  GYRO_ASSERT_OK_AND_ASSIGN(LocalCompensator local, LocalCompensator::LoadExportFile(path));
  EXPECT_EQ(local.info().serial, "TEST-0001");
  EXPECT_EQ(local.info().version, 7);
  EXPECT_EQ(local.info().parent_version, 6);
  EXPECT_EQ(local.info().station, "bench-1");
  EXPECT_EQ(local.info().created_at, absl::FromUnixSeconds(1700000000));

  const Record r = testing::SmoothRecord(500);
  const Compensation expected = RunLive(model, r).compensation;
  GYRO_ASSERT_OK_AND_ASSIGN(Compensation whole, local.CompensateRecord(r));
  ExpectBitIdentical(whole.compensated_bias_hz, expected.compensated_bias_hz);
  ExpectBitIdentical(whole.predicted_drift_hz, expected.predicted_drift_hz);

  // The stream, in uneven batches over two records, equals each record alone.
  LocalCompensator::Stream stream = local.OpenStream();
  for (std::uint32_t rec = 0; rec < 2; ++rec) {
    std::vector<double> got;
    for (const SampleBatch& b : SplitRecord(r, rec, 33)) {
      GYRO_ASSERT_OK_AND_ASSIGN(CompensatedBatch out, stream.Process(b));
      EXPECT_EQ(out.record_index, rec);
      got.insert(got.end(), out.compensated_bias_hz.begin(), out.compensated_bias_hz.end());
    }
    ExpectBitIdentical(got, expected.compensated_bias_hz);
  }
  // So does the per-sample path.
  stream.StartRecord();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto o = stream.Step(r.t_s[i], r.bias_hz[i], r.intensity_v[i]);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(o.predicted_drift_hz),
              std::bit_cast<std::uint64_t>(expected.predicted_drift_hz[i]));
  }

  GYRO_ASSERT_OK_AND_ASSIGN(LocalCompensator from_bytes,
                            LocalCompensator::FromModelBytes(EncodeModel(model)));
  EXPECT_EQ(from_bytes.info().serial, "TEST-0001");
  GYRO_ASSERT_OK_AND_ASSIGN(Compensation again, from_bytes.CompensateRecord(r));
  ExpectBitIdentical(again.compensated_bias_hz, expected.compensated_bias_hz);
}

// A model with confidence: the stream's and the per-sample path's
// drift_sigma_hz and flags are core's live path's, bit for bit.
TEST(LocalCompensatorTest, GivesTheLivePathsConfidenceAndFlags) {
  Model model = testing::HopModel({5}, 3, 11);
  model.confidence_scale = 1.5;
  const Record r = testing::HoppingRecord(900);
  const LiveRun expected = RunLive(model, r);
  ASSERT_EQ(expected.drift_sigma_hz.size(), r.size());
  GYRO_ASSERT_OK_AND_ASSIGN(LocalCompensator local,
                            LocalCompensator::FromModelBytes(EncodeModel(model)));
  LocalCompensator::Stream stream = local.OpenStream();
  std::vector<double> sigma;
  std::vector<std::uint32_t> flags;
  for (const SampleBatch& b : SplitRecord(r, 0, 41)) {
    GYRO_ASSERT_OK_AND_ASSIGN(CompensatedBatch out, stream.Process(b));
    sigma.insert(sigma.end(), out.drift_sigma_hz.begin(), out.drift_sigma_hz.end());
    flags.insert(flags.end(), out.flags.begin(), out.flags.end());
  }
  ExpectBitIdentical(sigma, expected.drift_sigma_hz);
  EXPECT_EQ(flags, expected.flags);
  stream.StartRecord();
  for (std::size_t i = 0; i < r.size(); ++i) {
    std::uint32_t f = 0;
    double s = -1.0;
    stream.Step(r.t_s[i], r.bias_hz[i], r.intensity_v[i], &f, &s);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(s),
              std::bit_cast<std::uint64_t>(expected.drift_sigma_hz[i]))
        << i;
    ASSERT_EQ(f, expected.flags[i]) << i;
  }
}

TEST(LocalCompensatorTest, RefusesMissingCorruptAndTruncatedFiles) {
  testing::TempDir dir;
  EXPECT_THAT(LocalCompensator::LoadExportFile(dir.File("missing.gyroexp")),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("missing.gyroexp")));
  const std::string file = EncodeExportFile(Exported(testing::RandomModel({3}, 1, 2)));
  std::string flipped = file;
  flipped[flipped.size() / 2] ^= 0x40;
  EXPECT_THAT(LocalCompensator::FromExportFile(flipped), StatusIs(absl::StatusCode::kDataLoss));
  EXPECT_THAT(LocalCompensator::FromExportFile(file.substr(0, file.size() - 5)),
              StatusIs(absl::StatusCode::kDataLoss));
  EXPECT_THAT(LocalCompensator::FromExportFile("hello"), StatusIs(absl::StatusCode::kDataLoss));
  EXPECT_THAT(LocalCompensator::FromModelBytes("GYROMDL"), StatusIs(absl::StatusCode::kDataLoss));
}

TEST(LocalCompensatorTest, StreamChecksBatchesLikeTheServer) {
  GYRO_ASSERT_OK_AND_ASSIGN(
      LocalCompensator local,
      LocalCompensator::FromModelBytes(EncodeModel(testing::RandomModel({3}, 1, 5))));
  const Record r = testing::SmoothRecord(100);
  const std::vector<SampleBatch> batches = SplitRecord(r, 0, 40);
  LocalCompensator::Stream stream = local.OpenStream();
  SampleBatch skip = batches[0];
  skip.record_index = 1;
  EXPECT_THAT(stream.Process(skip),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("record_index 1")));
  ASSERT_THAT(stream.Process(batches[0]), IsOk());
  SampleBatch nan = batches[1];
  nan.bias_hz[3] = std::nan("");
  EXPECT_THAT(stream.Process(nan),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 43: bias_hz is NaN")));
  SampleBatch back = batches[1];
  back.t_s[0] = r.t_s[39];  // repeats the previous batch's last time
  EXPECT_THAT(stream.Process(back),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("sample 40: t_s")));
  SampleBatch ragged = batches[1];
  ragged.intensity_v.pop_back();
  EXPECT_THAT(stream.Process(ragged),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("length")));
  SampleBatch empty;
  EXPECT_THAT(stream.Process(empty),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("empty")));
  // Rejected batches consumed nothing: the record goes on where it was.
  ASSERT_THAT(stream.Process(batches[1]), IsOk());
  GYRO_ASSERT_OK_AND_ASSIGN(CompensatedBatch last, stream.Process(batches[2]));
  GYRO_ASSERT_OK_AND_ASSIGN(Compensation whole, local.CompensateRecord(r));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(last.predicted_drift_hz.back()),
            std::bit_cast<std::uint64_t>(whole.predicted_drift_hz.back()));
  Record invalid = r;
  invalid.intensity_v[7] = INFINITY;
  EXPECT_THAT(local.CompensateRecord(invalid), StatusIs(absl::StatusCode::kInvalidArgument));
}

}  // namespace
}  // namespace gyrocomp
