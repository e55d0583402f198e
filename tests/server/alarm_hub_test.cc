// AlarmHub: alarms stored in a real SQLite registry with exact evidence,
// handed to matching subscribers only, counted per serial; and the
// evidence text round trip.

#include "server/engine/alarm_hub.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "core/model/model_codec.h"
#include "registry/sqlite_registry.h"
#include "server/engine/alarm_evidence.h"
#include "sim/fixtures/models.h"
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

class AlarmHubTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GYRO_ASSERT_OK_AND_ASSIGN(registry_, OpenSqliteRegistry(dir_.File("r.db")));
    for (const char* serial : {"G-1", "G-2", "H-1"}) {
      Model model = RandomModel({3}, 1, 1);
      model.serial = serial;
      NewModelVersion v;
      v.serial = serial;
      v.model_bytes = EncodeModel(model);
      v.recipe = "test";
      v.report_json = "{}";
      v.data_fingerprint = std::string(64, '0');
      ASSERT_THAT(registry_->PutVersion(v), IsOk());
    }
    hub_ = std::make_unique<AlarmHub>(registry_.get());
  }
  TempDir dir_;
  std::unique_ptr<ModelRegistry> registry_;
  std::unique_ptr<AlarmHub> hub_;
};

TEST_F(AlarmHubTest, StoresEveryAlarmWithExactEvidence) {
  absl::Status stored;
  const StreamAlarm a = hub_->Publish("G-1", 1, "ipv4:127.0.0.1:9", Event(true, 0.3), &stored);
  ASSERT_THAT(stored, IsOk());
  EXPECT_GT(a.id, 0);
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
  absl::Status stored;
  const StreamAlarm a = hub_->Publish("NO-SUCH", 1, "p", Event(true, 0.5), &stored);
  EXPECT_THAT(stored, StatusIs(absl::StatusCode::kNotFound));
  EXPECT_EQ(a.id, 0);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].serial, "NO-SUCH");
}

TEST_F(AlarmHubTest, SubscribersGetTheirPrefixUntilTheyLeave) {
  std::vector<std::string> g, all;
  auto sub_g = hub_->Subscribe("G-", [&](const StreamAlarm& a) { g.push_back(a.serial); });
  auto sub_all = hub_->Subscribe("", [&](const StreamAlarm& a) { all.push_back(a.serial); });
  hub_->Publish("G-1", 1, "p", Event(true, 0.3));
  hub_->Publish("H-1", 1, "p", Event(true, 0.3));
  sub_g.reset();
  hub_->Publish("G-2", 1, "p", Event(true, 0.3));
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
  EXPECT_EQ(seen.load(), 100);
  GYRO_ASSERT_OK_AND_ASSIGN(std::vector<StreamAlarm> got, hub_->Recent("G-1", 1000));
  EXPECT_EQ(got.size(), 100u);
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
