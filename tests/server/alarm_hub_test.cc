// AlarmHub: alarms stored in a real SQLite registry with exact evidence,
// handed to matching subscribers only, counted per serial; and the
// evidence text round trip.

#include "server/engine/alarm_hub.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "registry/sqlite_registry.h"
#include "server/engine/alarm_evidence.h"
#include "tests/server/test_server.h"
#include "tests/testutil/forwarding_registry.h"
#include "tests/testutil/status_matchers.h"
#include "tests/testutil/temp_dir.h"

namespace gyrocomp::testing {
namespace {

using ::testing::HasSubstr;

DriftAlarmEvent Event(bool raised, double gain) {
  DriftAlarmEvent e;
  e.raised = raised;
  e.evidence.window_start_t_s = 12.5;
  e.evidence.window_end_t_s = 7212.5;
  e.evidence.blocks = 119;
  e.evidence.gain = gain;
  e.evidence.gain_se = 1.0 / 3.0;
  e.evidence.z = (std::fabs(gain) - 0.1) / (1.0 / 3.0);
  e.evidence.tolerance = 0.1;
  e.evidence.threshold = 3.0;
  e.evidence.excitation_hz = 0.1 + 0.2;
  e.evidence.residual_sigma_hz = 1e-300;
  return e;
}

// Fails AppendAlarm UNAVAILABLE `failures` times, then stores; optionally
// holds every AppendAlarm until released.
class FlakyAlarmRegistry : public ForwardingRegistry {
 public:
  using ForwardingRegistry::ForwardingRegistry;
  std::atomic<int> failures{0};
  std::atomic<int> attempts{0};
  std::mutex hold;  // locked by a test: AppendAlarm waits

  absl::StatusOr<std::int64_t> AppendAlarm(const StoredAlarm& alarm) override {
    std::lock_guard<std::mutex> wait(hold);
    attempts.fetch_add(1);
    if (failures.load() > 0) {
      failures.fetch_sub(1);
      return absl::UnavailableError("registry down");
    }
    return ForwardingRegistry::AppendAlarm(alarm);
  }
};

// The alarms a subscriber was handed (on the hub's writer thread).
class SeenAlarms {
 public:
  std::function<void(const StreamAlarm&)> Callback() {
    return [this](const StreamAlarm& a) {
      std::lock_guard<std::mutex> lock(mu_);
      alarms_.push_back(a);
    };
  }
  std::vector<StreamAlarm> Get() {
    std::lock_guard<std::mutex> lock(mu_);
    return alarms_;
  }

 private:
  std::mutex mu_;
  std::vector<StreamAlarm> alarms_;
};

class AlarmHubTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GYRO_ASSERT_OK_AND_ASSIGN(std::unique_ptr<ModelRegistry> sqlite,
                              OpenSqliteRegistry(dir_.File("r.db")));
    for (const char* serial : {"G-1", "G-2", "H-1"}) PutRandomModel(*sqlite, serial, 1);
    auto flaky = std::make_unique<FlakyAlarmRegistry>(std::move(sqlite));
    flaky_ = flaky.get();
    registry_ = std::move(flaky);
    // Rounds only when asked (Publish, Flush): the attempts are counted exactly.
    hub_ = std::make_unique<AlarmHub>(registry_.get(), absl::Hours(1));
  }
  TempDir dir_;
  std::unique_ptr<ModelRegistry> registry_;
  FlakyAlarmRegistry* flaky_ = nullptr;
  std::unique_ptr<AlarmHub> hub_;
};

TEST_F(AlarmHubTest, StoresEveryAlarmWithExactEvidence) {
  std::vector<StreamAlarm> seen;
  auto sub = hub_->Subscribe("", [&](const StreamAlarm& a) { seen.push_back(a); });
  hub_->Publish("G-1", 1, "ipv4:127.0.0.1:9", Event(true, 0.3));
  ASSERT_THAT(hub_->Flush(), IsOk());
  ASSERT_EQ(seen.size(), 1u);
  const StreamAlarm& a = seen[0];
  EXPECT_GT(a.id, 0);
  EXPECT_EQ(a.store_error, "");
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<StreamAlarm> got, hub_->Recent("G-", 10));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, a.id);
  EXPECT_EQ(got[0].at_unix_ms, a.at_unix_ms);
  EXPECT_EQ(got[0].peer, "ipv4:127.0.0.1:9");
  const DriftEvidence& e = got[0].event.evidence;
  const DriftEvidence& want = a.event.evidence;
  EXPECT_EQ(e.gain, want.gain);
  EXPECT_EQ(e.gain_se, want.gain_se);
  EXPECT_EQ(e.z, want.z);
  EXPECT_EQ(e.excitation_hz, want.excitation_hz);
  EXPECT_EQ(e.residual_sigma_hz, want.residual_sigma_hz);
  EXPECT_EQ(e.blocks, 119);
  EXPECT_EQ(e.window_start_t_s, 12.5);
  EXPECT_TRUE(got[0].event.raised);
}

TEST_F(AlarmHubTest, AnAlarmThatCannotBeStoredStillReachesWatchers) {
  std::vector<StreamAlarm> seen;
  auto sub = hub_->Subscribe("", [&](const StreamAlarm& a) { seen.push_back(a); });
  hub_->Publish("NO-SUCH", 1, "p", Event(true, 0.5));
  // Publish starts a round at once; a Flush that finds it finished returns
  // OK (BackgroundWriter::Flush reports the round it waited for), so the
  // delivery below is what says why.
  const absl::Status flushed = hub_->Flush();
  EXPECT_TRUE(flushed.ok() || absl::IsNotFound(flushed)) << flushed;
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].serial, "NO-SUCH");
  EXPECT_EQ(seen[0].id, 0);
  EXPECT_THAT(seen[0].store_error, HasSubstr("NO-SUCH"));
  EXPECT_EQ(flaky_->attempts.load(), 1);  // NOT_FOUND is not tried again
}

// Publish never waits for the registry: with every write held, a stream's
// thread still publishes, and the counts move at once.
TEST_F(AlarmHubTest, PublishDoesNotWaitForTheRegistry) {
  std::atomic<int> seen{0};
  auto sub = hub_->Subscribe("", [&](const StreamAlarm&) { seen.fetch_add(1); });
  {
    std::lock_guard<std::mutex> held(flaky_->hold);
    for (int i = 0; i < 10; ++i) hub_->Publish("G-1", 1, "p", Event(true, 0.3));
    EXPECT_EQ(hub_->Counts().at("G-1").raised, 10);
    EXPECT_EQ(seen.load(), 0);
  }
  ASSERT_THAT(hub_->Flush(), IsOk());
  EXPECT_EQ(seen.load(), 10);
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<StreamAlarm> got, hub_->Recent("G-1", 100));
  EXPECT_EQ(got.size(), 10u);
}

TEST_F(AlarmHubTest, AnUnavailableRegistryIsTriedAgain) {
  SeenAlarms seen;
  auto sub = hub_->Subscribe("", seen.Callback());
  flaky_->failures = AlarmHub::kStoreAttempts - 1;
  hub_->Publish("G-1", 1, "p", Event(true, 0.3));
  // Each Flush() covers one more attempt.
  for (int i = 0; i < AlarmHub::kStoreAttempts; ++i) hub_->Flush().IgnoreError();
  EXPECT_EQ(flaky_->attempts.load(), AlarmHub::kStoreAttempts);
  const std::vector<StreamAlarm> got = seen.Get();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_GT(got[0].id, 0);
  EXPECT_EQ(got[0].store_error, "");
}

TEST_F(AlarmHubTest, AnAlarmIsGivenUpAfterItsAttempts) {
  SeenAlarms seen;
  auto sub = hub_->Subscribe("", seen.Callback());
  flaky_->failures = 1000;
  hub_->Publish("G-1", 1, "p", Event(true, 0.3));
  // Publish starts a round at once, so which Flush covers which attempt
  // depends on timing: flush until the attempts are used up, then once more
  // (a given-up alarm is not tried again).
  absl::Status first = hub_->Flush();
  EXPECT_THAT(first, StatusIs(absl::StatusCode::kUnavailable));
  for (int i = 0; i < 10 && flaky_->attempts.load() < AlarmHub::kStoreAttempts; ++i) {
    hub_->Flush().IgnoreError();
  }
  hub_->Flush().IgnoreError();
  EXPECT_EQ(flaky_->attempts.load(), AlarmHub::kStoreAttempts);
  const std::vector<StreamAlarm> got = seen.Get();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 0);
  EXPECT_THAT(got[0].store_error, HasSubstr("registry down"));
}

TEST_F(AlarmHubTest, SubscribersGetTheirPrefixUntilTheyLeave) {
  std::vector<std::string> g, all;
  auto sub_g = hub_->Subscribe("G-", [&](const StreamAlarm& a) { g.push_back(a.serial); });
  auto sub_all = hub_->Subscribe("", [&](const StreamAlarm& a) { all.push_back(a.serial); });
  hub_->Publish("G-1", 1, "p", Event(true, 0.3));
  hub_->Publish("H-1", 1, "p", Event(true, 0.3));
  ASSERT_THAT(hub_->Flush(), IsOk());
  sub_g.reset();
  hub_->Publish("G-2", 1, "p", Event(true, 0.3));
  ASSERT_THAT(hub_->Flush(), IsOk());
  EXPECT_EQ(g, (std::vector<std::string>{"G-1"}));
  EXPECT_EQ(all, (std::vector<std::string>{"G-1", "H-1", "G-2"}));
}

TEST_F(AlarmHubTest, CountsRaisesAndAlarmedStreams) {
  hub_->Publish("G-1", 1, "p", Event(true, 0.3));
  hub_->Publish("G-1", 1, "q", Event(true, 0.3));
  hub_->Publish("G-1", 1, "q", Event(false, 0.0));
  hub_->Publish("H-1", 1, "p", Event(true, 0.3));
  hub_->StreamEnded("H-1");
  const auto counts = hub_->Counts();
  EXPECT_EQ(counts.at("G-1").raised, 2);
  EXPECT_EQ(counts.at("G-1").alarmed_streams, 1);
  EXPECT_EQ(counts.at("H-1").raised, 1);
  EXPECT_EQ(counts.at("H-1").alarmed_streams, 0);
}

// Publishers on several threads while subscribers come and go: every
// subscriber that stays sees every alarm, and leaving never races a call.
TEST_F(AlarmHubTest, ConcurrentPublishersAndSubscribers) {
  std::atomic<int> seen{0};
  auto stays = hub_->Subscribe("G-", [&](const StreamAlarm&) { seen.fetch_add(1); });
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 25; ++i) hub_->Publish("G-1", 1, "p", Event(i % 2 == 0, 0.3));
    });
  }
  threads.emplace_back([&] {
    for (int i = 0; i < 50; ++i) {
      auto passing = hub_->Subscribe("", [](const StreamAlarm&) {});
    }
  });
  for (std::thread& t : threads) t.join();
  ASSERT_THAT(hub_->Flush(), IsOk());
  EXPECT_EQ(seen.load(), 100);
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<StreamAlarm> got, hub_->Recent("G-1", 1000));
  EXPECT_EQ(got.size(), 100u);
}

// The hub's last round at destruction stores and delivers what is queued.
TEST_F(AlarmHubTest, DestructionStoresWhatIsQueued) {
  std::atomic<int> seen{0};
  {
    auto sub = hub_->Subscribe("", [&](const StreamAlarm&) { seen.fetch_add(1); });
    std::lock_guard<std::mutex> held(flaky_->hold);
    hub_->Publish("G-1", 1, "p", Event(true, 0.3));
  }
  hub_.reset();
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<StoredAlarm> rows, registry_->ListAlarms("G-1", 10));
  EXPECT_EQ(rows.size(), 1u);
}

// Two servers on one registry: a kFleet subscriber of the second gets the
// first's alarms (with their registry ids) once they are stored, its own
// alarms once, and nothing from before it subscribed; a kThisServer
// subscriber gets only its own server's.
TEST_F(AlarmHubTest, FleetSubscribersGetEveryServersAlarmsOnce) {
  AlarmHub other(registry_.get(), absl::Hours(1));
  other.Publish("G-2", 1, "before", Event(true, 0.5));
  ASSERT_THAT(other.Flush(), IsOk());

  SeenAlarms fleet, local;
  auto fleet_sub = hub_->Subscribe("G-", fleet.Callback(), AlarmHub::Scope::kFleet);
  auto local_sub = hub_->Subscribe("G-", local.Callback());
  ASSERT_THAT(hub_->Flush(), IsOk());  // the fleet watch notes what is there
  EXPECT_TRUE(fleet.Get().empty());

  other.Publish("G-1", 1, "peer-a", Event(true, 0.4));
  other.Publish("H-1", 1, "peer-a", Event(true, 0.4));  // another prefix
  ASSERT_THAT(other.Flush(), IsOk());
  hub_->Publish("G-2", 1, "peer-b", Event(true, 0.3));
  ASSERT_THAT(hub_->Flush(), IsOk());
  ASSERT_THAT(hub_->Flush(), IsOk());  // one more round: nothing twice

  const std::vector<StreamAlarm> got = fleet.Get();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].peer, "peer-b");  // its own: at once, from the store
  EXPECT_EQ(got[1].peer, "peer-a");  // the other server's: from the registry
  EXPECT_EQ(got[1].serial, "G-1");
  EXPECT_GT(got[1].id, 0);
  EXPECT_NEAR(got[1].event.evidence.gain, 0.4, 0.0);
  ASSERT_EQ(local.Get().size(), 1u);
  EXPECT_EQ(local.Get()[0].peer, "peer-b");

  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<StreamAlarm> stored, hub_->Recent("G-", 10));
  ASSERT_EQ(stored.size(), 3u);
  EXPECT_EQ(stored[1].id, got[1].id);  // newest first: peer-b, peer-a, before
}

TEST(AlarmEvidenceTest, RoundTripsExactlyAndRejectsGarbage) {
  const DriftEvidence e = Event(true, 0.1 + 0.2).evidence;
  const std::string text = EncodeEvidence(e);
  EXPECT_THAT(text, HasSubstr("blocks=119"));
  EXPECT_THAT(text, HasSubstr("gain=0.30000000000000004"));
  GYRO_ASSERT_OK_AND_ASSIGN(DriftEvidence back, DecodeEvidence(text));
  EXPECT_EQ(EncodeEvidence(back), text);
  EXPECT_EQ(back.gain, e.gain);
  EXPECT_EQ(back.residual_sigma_hz, e.residual_sigma_hz);
  GYRO_ASSERT_OK_AND_ASSIGN(DriftEvidence partial, DecodeEvidence("gain=0.5 future_key=3"));
  EXPECT_EQ(partial.gain, 0.5);
  EXPECT_EQ(partial.z, 0.0);
  EXPECT_THAT(DecodeEvidence("gain=abc"), StatusIs(absl::StatusCode::kDataLoss, HasSubstr("gain")));
}

}  // namespace
}  // namespace gyrocomp::testing
