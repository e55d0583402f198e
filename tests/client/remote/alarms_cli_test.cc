// `gyrocomp alarms watch|list` and Client::WatchAlarms / ListAlarms against
// a real gyrocomp-server: an aged simulated gyro's start-up stream raises a
// drift alarm that a running `alarms watch` prints and `alarms list` keeps.

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "client/client.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "sim/ageing.h"
#include "sim/simulator.h"
#include "tests/client/remote/cli_runner.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::CliProcess;
using ::gyrocomp::testing::CliResult;
using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::RunCli;
using ::gyrocomp::testing::ServerProcess;
using ::testing::HasSubstr;

// Its aged start-up alarms at 540 s (reproduction/alarm_study.h).
constexpr char kSerial[] = "AGEING-0001";

TEST(AlarmsCliTest, WatchPrintsTheAlarmAndListKeepsIt) {
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ServerProcess> server, ServerProcess::Start());
  const testing::Env env = {{"GYROCOMP_SERVER", server->address()}};
  ClientOptions options;
  options.addresses = {server->address()};
  GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<Client> client, Client::Create(options));

  std::vector<Record> train;
  for (sim::Scenario s :
       {sim::Scenario::kStartup, sim::Scenario::kModeHop, sim::Scenario::kCurrentStep}) {
    for (std::uint64_t seed : {1, 2}) train.push_back(sim::Simulate(kSerial, s, seed)->record);
  }
  TrainSpec spec;
  spec.serial = kSerial;
  ASSERT_THAT(client->Train(spec, train).status(), IsOk());

  CliProcess watch({"alarms", "watch", "AGEING-", "--count", "1", "--for", "120", "--json"}, env);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the watch reaches the server

  sim::SimOptions o;
  o.duration_s = 3600.0;
  const Record aged =
      sim::SimulateGyro(sim::Aged(sim::ParamsForSerial(kSerial), {.coupling_change = 0.3}),
                        sim::Scenario::kStartup, 7, o)
          ->record;
  ASSERT_THAT(client->CompensateRecord(kSerial, ModelSelector::Version(1), aged).status(), IsOk());

  const CliResult watched = watch.Wait();
  ASSERT_EQ(watched.exit_code, 0) << watched.err;
  const nlohmann::json line = nlohmann::json::parse(watched.out, nullptr, false);
  ASSERT_FALSE(line.is_discarded()) << watched.out;
  EXPECT_EQ(line["serial"], kSerial);
  EXPECT_EQ(line["raised"], true);
  EXPECT_EQ(line["version"], 1);
  EXPECT_GT(line["gain"].get<double>(), 0.1);
  EXPECT_GE(line["z"].get<double>(), 3.0);

  CliResult listed = RunCli({"alarms", "list", "--json"}, env);
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  const nlohmann::json all = nlohmann::json::parse(listed.out);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0]["id"], line["id"]);

  listed = RunCli({"alarms", "list", "AGEING-0001"}, env);
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_THAT(listed.out, HasSubstr("RAISED"));
  EXPECT_THAT(listed.out, HasSubstr(kSerial));

  listed = RunCli({"alarms", "list", "OTHER-", "--json"}, env);
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_EQ(nlohmann::json::parse(listed.out).size(), 0u);

  const CliResult bad = RunCli({"alarms", "list", "--limit", "5000"}, env);
  EXPECT_EQ(bad.exit_code, 2) << bad.out;  // INVALID_ARGUMENT
  EXPECT_THAT(bad.err, HasSubstr("5000"));

  // A watch with nothing to see ends after its --for.
  const CliResult quiet = RunCli({"alarms", "watch", "NONE-", "--for", "0.5"}, env);
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.out, "");

  // The library's view of the same alarm.
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<DriftAlarmInfo> alarms, client->ListAlarms(kSerial));
  ASSERT_EQ(alarms.size(), 1u);
  EXPECT_TRUE(alarms[0].raised);
  EXPECT_NEAR(alarms[0].evidence.gain, line["gain"].get<double>(), 1e-12);
  EXPECT_LE(alarms[0].evidence.window_end_t_s, 1800.0);
}

}  // namespace
}  // namespace gyrocomp
