// Drift alarms across a fleet: two gyrocomp-server processes on one
// PostgreSQL registry. A gyro aged 30 % past its model streams a start-up
// record through Compensate on replica A; a WatchAlarms subscriber on
// replica B receives the alarm under A's registry id with its evidence, a
// watcher of another prefix on B receives nothing, and both replicas list
// the same alarm.

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/time/time.h"
#include "client/client.h"
#include "gtest/gtest.h"
#include "gyrocomp/v1/monitoring.grpc.pb.h"
#include "tests/fleet/fleet_client.h"
#include "tests/testutil/drift_alarm_fixtures.h"
#include "tests/testutil/postgres_cluster.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

v1::ListAlarmsResponse ListAlarms(v1::Monitoring::Stub& stub) {
  grpc::ClientContext context;
  v1::ListAlarmsRequest request;
  request.set_serial_prefix(kAgeingSerial);
  v1::ListAlarmsResponse listed;
  const grpc::Status status = stub.ListAlarms(&context, request, &listed);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return listed;
}

TEST(FleetAlarmsTest, AnAlarmRaisedOnOneReplicaReachesWatchersOnAnother) {
  GYRO_ASSERT_OK_AND_ASSIGN(std::string db, PostgresCluster::Shared().NewDatabase());
  ServerProcess::Options options;
  options.registry_path = db;
  GYRO_ASSERT_OK_AND_ASSIGN(auto replica_a, ServerProcess::Start(options));
  GYRO_ASSERT_OK_AND_ASSIGN(auto replica_b, ServerProcess::Start(options));
  auto client_a = FleetClient({replica_a->address()});
  ASSERT_NE(client_a, nullptr);
  auto monitoring_a = v1::Monitoring::NewStub(replica_a->Channel());
  auto monitoring_b = v1::Monitoring::NewStub(replica_b->Channel());

  TrainSpec spec;
  spec.serial = kAgeingSerial;  // the default recipe
  ASSERT_THAT(client_a->Train(spec, AgeingTrainingRecords()), IsOk());

  AlarmWatcher watcher(*monitoring_b, "AGEING-");
  AlarmWatcher other(*monitoring_b, "OTHER-");
  // A fleet watch's first registry round (one writer round, 2 s) only notes
  // what is there already; let it pass before the alarm is raised.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  ASSERT_THAT(
      client_a->CompensateRecord(kAgeingSerial, ModelSelector::Latest(), AgedStartUp(0.3, 7)),
      IsOk());

  const std::vector<v1::DriftAlarm> seen = watcher.WaitFor(1, std::chrono::seconds(30));
  ASSERT_GE(seen.size(), 1u) << "replica B's watcher got no alarm of replica A's stream";
  const v1::DriftAlarm& alarm = seen.front();
  EXPECT_TRUE(alarm.raised());
  EXPECT_EQ(alarm.serial(), kAgeingSerial);
  EXPECT_EQ(alarm.version(), 1);
  EXPECT_GT(alarm.gain(), alarm.tolerance());
  EXPECT_GE(alarm.z(), alarm.threshold());
  EXPECT_GE(alarm.blocks(), 8);
  EXPECT_LE(alarm.window_end_t_s(), 1800.0);
  EXPECT_FALSE(alarm.peer().empty());

  // Both replicas list it under the id B's watcher saw, with its evidence.
  const v1::ListAlarmsResponse listed_a = ListAlarms(*monitoring_a);
  const v1::ListAlarmsResponse listed_b = ListAlarms(*monitoring_b);
  ASSERT_GE(listed_a.alarms_size(), 1);
  ASSERT_EQ(listed_b.alarms_size(), listed_a.alarms_size());
  const v1::DriftAlarm& oldest = listed_a.alarms(listed_a.alarms_size() - 1);  // newest first
  EXPECT_EQ(oldest.id(), alarm.id());
  EXPECT_EQ(oldest.gain(), alarm.gain());
  EXPECT_EQ(oldest.z(), alarm.z());
  EXPECT_EQ(oldest.window_end_t_s(), alarm.window_end_t_s());
  EXPECT_EQ(listed_b.alarms(listed_b.alarms_size() - 1).id(), alarm.id());

  // Every alarm of the stream reaches B once, in id order.
  const std::vector<v1::DriftAlarm> all =
      watcher.WaitFor(static_cast<std::size_t>(listed_a.alarms_size()), std::chrono::seconds(10));
  ASSERT_EQ(all.size(), static_cast<std::size_t>(listed_a.alarms_size()));
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LT(all[i - 1].id(), all[i].id());
  EXPECT_TRUE(other.WaitFor(1, std::chrono::seconds(3)).empty());
  EXPECT_EQ(watcher.Stop().error_code(), grpc::StatusCode::CANCELLED);
}

}  // namespace
}  // namespace gyrocomp::testing
