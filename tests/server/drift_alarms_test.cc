// Drift alarms over a real gRPC TCP loopback: a model of the default recipe
// trained on a healthy simulated gyro; the same gyro aged (its coupling 30 %
// stronger) streams a start-up record through Compensate, and a
// WatchAlarms subscriber sees the alarm with its evidence, the registry keeps
// it and the metrics count it. A healthy stream raises none.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "gyrocomp/v1/monitoring.grpc.pb.h"
#include "tests/server/test_server.h"
#include "tests/testutil/drift_alarm_fixtures.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

constexpr const char* kSerial = kAgeingSerial;

class DriftAlarmsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<TestServer>(TestOptions(dir_));
    ASSERT_TRUE(server_->ok()) << server_->start_status();
    compensation_ = v1::Compensation::NewStub(server_->Channel());
    monitoring_ = v1::Monitoring::NewStub(server_->Channel());
    v1::TrainSpec spec;
    spec.set_serial(kSerial);  // the default recipe
    TrainCall trained = Train(*compensation_, spec, RecordsToBatches(AgeingTrainingRecords(), 500));
    ASSERT_TRUE(trained.status.ok()) << trained.status.error_message();
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<v1::Compensation::Stub> compensation_;
  std::unique_ptr<v1::Monitoring::Stub> monitoring_;
};

TEST_F(DriftAlarmsTest, AgedGyroIsAlarmedToWatchersWithItsEvidence) {
  AlarmWatcher watcher(*monitoring_, "AGEING-");
  AlarmWatcher other(*monitoring_, "OTHER-");
  // Let the watches reach the server before the alarm is raised.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const Record aged = AgedStartUp(0.3, 7);
  CompensateCall call = Compensate(
      *compensation_, CompensateRequests(Header(kSerial, 1), RecordsToBatches({aged}, 250)));
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();

  const std::vector<v1::DriftAlarm> seen = watcher.WaitFor(1);
  ASSERT_GE(seen.size(), 1u);
  const v1::DriftAlarm& alarm = seen.front();
  EXPECT_TRUE(alarm.raised());
  EXPECT_EQ(alarm.serial(), kSerial);
  EXPECT_EQ(alarm.version(), 1);
  EXPECT_EQ(alarm.id(), 1);
  EXPECT_GT(alarm.gain(), alarm.tolerance());
  EXPECT_GE(alarm.z(), alarm.threshold());
  EXPECT_DOUBLE_EQ(alarm.tolerance(), 0.1);
  EXPECT_DOUBLE_EQ(alarm.threshold(), 3.0);
  EXPECT_GT(alarm.gain_se(), 0.0);
  EXPECT_GE(alarm.blocks(), 8);
  // Raised within 30 minutes of the start-up.
  EXPECT_LE(alarm.window_end_t_s(), 1800.0);
  EXPECT_LT(alarm.window_start_t_s(), alarm.window_end_t_s());
  EXPECT_FALSE(alarm.peer().empty());
  EXPECT_TRUE(other.WaitFor(0).empty());

  grpc::ClientContext context;
  v1::ListAlarmsRequest request;
  request.set_serial_prefix("AGEING-0001");
  v1::ListAlarmsResponse listed;
  ASSERT_TRUE(monitoring_->ListAlarms(&context, request, &listed).ok());
  ASSERT_GE(listed.alarms_size(), 1);
  EXPECT_EQ(listed.alarms(listed.alarms_size() - 1).id(), alarm.id());
  EXPECT_EQ(listed.alarms(listed.alarms_size() - 1).gain(), alarm.gain());

  const std::string metrics = server_->server().metrics().Render(server_->server().engine());
  EXPECT_THAT(metrics, HasSubstr("gyrocomp_compensation_alarms_total{serial=\"AGEING-0001\"} 1"));
  // The stream has ended: no stream of the serial is alarmed now.
  EXPECT_THAT(metrics, HasSubstr("gyrocomp_compensation_alarm_active{serial=\"AGEING-0001\"} 0"));
  EXPECT_EQ(watcher.Stop().error_code(), grpc::StatusCode::CANCELLED);
  other.Stop();

  // The registry keeps it across a restart, evidence and all.
  server_.reset();
  server_ = std::make_unique<TestServer>(TestOptions(dir_));
  ASSERT_TRUE(server_->ok()) << server_->start_status();
  monitoring_ = v1::Monitoring::NewStub(server_->Channel());
  grpc::ClientContext again;
  v1::ListAlarmsResponse kept;
  ASSERT_TRUE(monitoring_->ListAlarms(&again, v1::ListAlarmsRequest(), &kept).ok());
  ASSERT_EQ(kept.alarms_size(), listed.alarms_size());
  EXPECT_EQ(kept.alarms(0).id(), listed.alarms(0).id());
  EXPECT_EQ(kept.alarms(0).gain(), listed.alarms(0).gain());
  EXPECT_EQ(kept.alarms(0).z(), listed.alarms(0).z());
  EXPECT_EQ(kept.alarms(0).window_end_t_s(), listed.alarms(0).window_end_t_s());
}

TEST_F(DriftAlarmsTest, HealthyGyroRaisesNoAlarm) {
  AlarmWatcher watcher(*monitoring_, "");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  CompensateCall call = Compensate(
      *compensation_,
      CompensateRequests(Header(kSerial, 1), RecordsToBatches({AgedStartUp(0.0, 7)}, 250)));
  ASSERT_TRUE(call.status.ok()) << call.status.error_message();
  grpc::ClientContext context;
  v1::ListAlarmsResponse listed;
  ASSERT_TRUE(monitoring_->ListAlarms(&context, v1::ListAlarmsRequest(), &listed).ok());
  EXPECT_EQ(listed.alarms_size(), 0);
  EXPECT_TRUE(watcher.WaitFor(0).empty());
}

TEST_F(DriftAlarmsTest, ListAlarmsRefusesALimitOutOfRange) {
  grpc::ClientContext context;
  v1::ListAlarmsRequest request;
  request.set_limit(1001);
  v1::ListAlarmsResponse listed;
  const grpc::Status s = monitoring_->ListAlarms(&context, request, &listed);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(s.error_message(), HasSubstr("1001"));
}

}  // namespace
}  // namespace gyrocomp::testing
