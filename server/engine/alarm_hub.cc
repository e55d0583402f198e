#include "server/engine/alarm_hub.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "server/engine/alarm_evidence.h"

namespace gyrocomp {

StreamAlarm AlarmHub::Publish(const std::string& serial, std::int64_t version,
                              const std::string& peer, const DriftAlarmEvent& event,
                              absl::Status* stored) {
  StreamAlarm alarm;
  alarm.serial = serial;
  alarm.version = version;
  alarm.peer = peer;
  alarm.event = event;
  alarm.at_unix_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
  StoredAlarm row;
  row.serial = serial;
  row.version = version;
  row.raised = event.raised;
  row.peer = peer;
  row.at = absl::FromUnixMillis(alarm.at_unix_ms);
  row.evidence = EncodeEvidence(event.evidence);
  absl::StatusOr<std::int64_t> id = registry_->AppendAlarm(row);
  if (id.ok()) alarm.id = *id;
  if (stored != nullptr) *stored = id.status();
  std::vector<std::shared_ptr<Subscriber>> targets;
  {
    std::lock_guard<std::mutex> lock(mu_);
    SerialCounts& counts = counts_[serial];
    if (event.raised) {
      ++counts.raised;
      ++counts.alarmed_streams;
    } else if (counts.alarmed_streams > 0) {
      --counts.alarmed_streams;
    }
    for (const auto& s : subscribers_) {
      if (absl::StartsWith(serial, s->prefix)) targets.push_back(s);
    }
  }
  for (const auto& s : targets) {
    std::lock_guard<std::mutex> calling(s->calling);
    if (s->on_alarm) s->on_alarm(alarm);
  }
  return alarm;
}

void AlarmHub::StreamEnded(const std::string& serial) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = counts_.find(serial);
  if (it != counts_.end() && it->second.alarmed_streams > 0) --it->second.alarmed_streams;
}

std::unique_ptr<AlarmHub::Subscription> AlarmHub::Subscribe(
    std::string serial_prefix, std::function<void(const StreamAlarm&)> on_alarm) {
  auto subscriber = std::make_shared<Subscriber>();
  subscriber->prefix = std::move(serial_prefix);
  subscriber->on_alarm = std::move(on_alarm);
  {
    std::lock_guard<std::mutex> lock(mu_);
    subscribers_.push_back(subscriber);
  }
  return std::unique_ptr<Subscription>(new Subscription(this, std::move(subscriber)));
}

AlarmHub::Subscription::~Subscription() {
  {
    std::lock_guard<std::mutex> lock(hub_->mu_);
    auto& subs = hub_->subscribers_;
    subs.erase(std::remove(subs.begin(), subs.end(), subscriber_), subs.end());
  }
  // A publisher that took this subscriber before the erase may be calling
  // it: wait for it, then make sure no later call does anything.
  std::lock_guard<std::mutex> calling(subscriber_->calling);
  subscriber_->on_alarm = nullptr;
}

absl::StatusOr<std::vector<StreamAlarm>> AlarmHub::Recent(const std::string& serial_prefix,
                                                          int limit) const {
  absl::StatusOr<std::vector<StoredAlarm>> rows = registry_->ListAlarms(serial_prefix, limit);
  if (!rows.ok()) return rows.status();
  std::vector<StreamAlarm> out;
  for (const StoredAlarm& row : *rows) {
    absl::StatusOr<DriftEvidence> evidence = DecodeEvidence(row.evidence);
    if (!evidence.ok()) {
      return absl::DataLossError(
          absl::StrCat("alarm ", row.id, " of ", row.serial, ": ", evidence.status().message()));
    }
    StreamAlarm a;
    a.id = row.id;
    a.at_unix_ms = absl::ToUnixMillis(row.at);
    a.serial = row.serial;
    a.version = row.version;
    a.peer = row.peer;
    a.event = {row.raised, *evidence};
    out.push_back(std::move(a));
  }
  return out;
}

std::map<std::string, AlarmHub::SerialCounts> AlarmHub::Counts() const {
  std::lock_guard<std::mutex> lock(mu_);
  return counts_;
}

}  // namespace gyrocomp
