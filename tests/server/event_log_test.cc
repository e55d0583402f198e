// Structured logs: the logfmt line format, and a server with tokens whose
// log, captured during real calls, has one event line per call and never a
// token or a sample value.

#include "server/rpc/event_log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "spdlog/sinks/ostream_sink.h"
#include "spdlog/spdlog.h"
#include "tests/server/test_server.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(LogEventTest, PlainValuesStayPlainOthersAreQuoted) {
  EXPECT_EQ(LogEvent("train.stored")
                .With("serial", "GYRO-7")
                .With("version", std::int64_t{3})
                .With("elapsed_s", 4.25)
                .With("alias", "")
                .line(),
            "event=train.stored serial=GYRO-7 version=3 elapsed_s=4.25 alias=\"\"");
  // A value cannot forge a field or a second line.
  EXPECT_EQ(LogEvent("e").With("station", "a b=c\"d\\\ne\x01").line(),
            "event=e station=\"a b=c\\\"d\\\\\\ne\\x01\"");
}

constexpr char kToken[] = "very-secret-token-0123456789";

TEST(EventLogServerTest, CallsAreLoggedAsEventsWithoutTokensOrSamples) {
  TempDir dir;
  WriteTokensFile(dir.File("tokens"), std::string(kToken) + " admin calib-eng\n");
  ServerOptions options = TestOptions(dir);
  options.tokens_path = dir.File("tokens");
  TestServer server(options);
  ASSERT_TRUE(server.ok()) << server.start_status();

  std::ostringstream captured;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(captured);
  spdlog::default_logger()->sinks().push_back(sink);
  spdlog::set_level(spdlog::level::debug);

  auto compensation = v1::Compensation::NewStub(server.Channel());
  const std::vector<Record> records = SimRecords("GYRO-L", 2, 9);
  const std::vector<v1::SampleBatch> batches = RecordsToBatches(records, 300);
  TrainCall train = Train(*compensation, LinearSpec("GYRO-L"), batches, kToken);
  ASSERT_TRUE(train.status.ok()) << train.status.error_message();
  CompensateCall call =
      Compensate(*compensation, CompensateRequests(Header("GYRO-L", 1), batches), kToken);
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  // A wrong token is logged as UNAUTHENTICATED, without the token.
  const std::string wrong = "wrong-token-abcdefghijklmnop";
  EXPECT_EQ(Compensate(*compensation, CompensateRequests(Header("GYRO-L", 1), batches), wrong)
                .status.error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // rpc.end after the status

  spdlog::set_level(spdlog::level::warn);
  spdlog::default_logger()->sinks().pop_back();
  const std::string log = captured.str();
  EXPECT_THAT(log, HasSubstr("event=train.start serial=GYRO-L"));
  EXPECT_THAT(log, HasSubstr("station=bench-test"));
  EXPECT_THAT(log, HasSubstr("event=train.stored serial=GYRO-L version=1"));
  EXPECT_THAT(log, HasSubstr("event=compensate.open serial=GYRO-L version=1"));
  EXPECT_THAT(log, HasSubstr("method=/gyrocomp.v1.Compensation/Compensate peer=ipv4:127.0.0.1:"));
  EXPECT_THAT(log, HasSubstr("code=UNAUTHENTICATED"));
  EXPECT_THAT(log, Not(HasSubstr(kToken)));
  EXPECT_THAT(log, Not(HasSubstr(wrong)));
  // No sample value: the first bias and intensity of the data, as any
  // float formatting with 6 or more significant digits would print them.
  char bias[32], intensity[32];
  std::snprintf(bias, sizeof(bias), "%.6g", records[0].bias_hz[1]);
  std::snprintf(intensity, sizeof(intensity), "%.6g", records[0].intensity_v[1]);
  EXPECT_THAT(log, Not(HasSubstr(bias)));
  EXPECT_THAT(log, Not(HasSubstr(intensity)));
  // Every line the server wrote during the calls is an event line.
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_THAT(line, HasSubstr("event=")) << line;
  }
}

}  // namespace
}  // namespace gyrocomp::testing
