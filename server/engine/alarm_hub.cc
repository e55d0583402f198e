#include "server/engine/alarm_hub.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "server/engine/alarm_evidence.h"

namespace gyrocomp {

AlarmHub::AlarmHub(ModelRegistry* registry, absl::Duration retry_interval)
    : registry_(registry), writer_(retry_interval, [this] { return Round(); }) {}

void AlarmHub::Publish(const std::string& serial, std::int64_t version, const std::string& peer,
                       const DriftAlarmEvent& event) {
  Queued q;
  q.alarm.serial = serial;
  q.alarm.version = version;
  q.alarm.peer = peer;
  q.alarm.event = event;
  q.alarm.at_unix_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                           .count();
  {
    std::lock_guard<std::mutex> lock(mu_);
    SerialCounts& counts = counts_[serial];
    if (event.raised) {
      ++counts.raised;
      ++counts.alarmed_streams;
    } else if (counts.alarmed_streams > 0) {
      --counts.alarmed_streams;
    }
    queue_.push_back(std::move(q));
  }
  writer_.Queued(/*write_now=*/true);
}

absl::Status AlarmHub::Flush() { return writer_.Flush(); }

absl::Status AlarmHub::Round() {
  std::deque<Queued> batch;
  {
    std::lock_guard<std::mutex> lock(mu_);
    batch.swap(queue_);
  }
  absl::Status first;
  std::deque<Queued> retry;
  for (Queued& q : batch) {
    StoredAlarm row;
    row.serial = q.alarm.serial;
    row.version = q.alarm.version;
    row.raised = q.alarm.event.raised;
    row.peer = q.alarm.peer;
    row.at = absl::FromUnixMillis(q.alarm.at_unix_ms);
    row.evidence = EncodeEvidence(q.alarm.event.evidence);
    absl::StatusOr<std::int64_t> id = registry_->AppendAlarm(row);
    ++q.attempts;
    if (!id.ok() && first.ok()) first = id.status();
    if (!id.ok() && absl::IsUnavailable(id.status()) && q.attempts < kStoreAttempts) {
      retry.push_back(std::move(q));
      continue;
    }
    if (id.ok()) {
      q.alarm.id = *id;
      if (fleet_watching_) fleet_seen_.insert(*id);
    } else {
      q.alarm.store_error = id.status().ToString();
    }
    Deliver(q.alarm, /*from_this_server=*/true);
  }
  if (!retry.empty()) {
    // Ahead of what was published meanwhile; counted again, so a later Flush() waits for the next
    // attempt.
    {
      std::lock_guard<std::mutex> lock(mu_);
      queue_.insert(queue_.begin(), std::make_move_iterator(retry.begin()),
                    std::make_move_iterator(retry.end()));
    }
    for (std::size_t i = 0; i < retry.size(); ++i) writer_.Queued();
  }
  PollFleet();
  return first;
}

void AlarmHub::PollFleet() {
  bool wanted = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (const auto& s : subscribers_) wanted = wanted || s->scope == Scope::kFleet;
  }
  if (!wanted) {
    fleet_watching_ = false;
    fleet_seen_.clear();
    return;
  }
  absl::StatusOr<std::vector<StreamAlarm>> rows =
      ReadStored("", kFleetPollLimit, /*skip_undecodable=*/true);
  if (!rows.ok()) return;  // the next round reads again
  const bool first_poll = !fleet_watching_;
  fleet_watching_ = true;
  // Newest first: hand on in id order.
  for (auto it = rows->rbegin(); it != rows->rend(); ++it) {
    if (!fleet_seen_.insert(it->id).second || first_poll) continue;
    Deliver(*it, /*from_this_server=*/false);
  }
  // Ids below the oldest listed can no longer be listed: forget them.
  if (!rows->empty())
    fleet_seen_.erase(fleet_seen_.begin(), fleet_seen_.lower_bound(rows->back().id));
}

void AlarmHub::Deliver(const StreamAlarm& alarm, bool from_this_server) {
  std::vector<std::shared_ptr<Subscriber>> targets;
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (const auto& s : subscribers_) {
      if (!from_this_server && s->scope != Scope::kFleet) continue;
      if (absl::StartsWith(alarm.serial, s->prefix)) targets.push_back(s);
    }
  }
  for (const auto& s : targets) {
    std::lock_guard<std::mutex> calling(s->calling);
    if (s->on_alarm) s->on_alarm(alarm);
  }
}

void AlarmHub::StreamEnded(const std::string& serial) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = counts_.find(serial);
  if (it != counts_.end() && it->second.alarmed_streams > 0) --it->second.alarmed_streams;
}

std::unique_ptr<AlarmHub::Subscription> AlarmHub::Subscribe(
    std::string serial_prefix, std::function<void(const StreamAlarm&)> on_alarm, Scope scope) {
  auto subscriber = std::make_shared<Subscriber>();
  subscriber->scope = scope;
  subscriber->prefix = std::move(serial_prefix);
  subscriber->on_alarm = std::move(on_alarm);
  {
    std::lock_guard<std::mutex> lock(mu_);
    subscribers_.push_back(subscriber);
  }
  // A round now, so the fleet watch notes what is there from about now on.
  if (scope == Scope::kFleet) writer_.Queued(/*write_now=*/true);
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
  writer_.Flush().IgnoreError();  // a store error is the publisher's, not this read's
  return ReadStored(serial_prefix, limit, /*skip_undecodable=*/false);
}

absl::StatusOr<std::vector<StreamAlarm>> AlarmHub::ReadStored(const std::string& serial_prefix,
                                                              int limit,
                                                              bool skip_undecodable) const {
  absl::StatusOr<std::vector<StoredAlarm>> rows = registry_->ListAlarms(serial_prefix, limit);
  if (!rows.ok()) return rows.status();
  std::vector<StreamAlarm> out;
  for (const StoredAlarm& row : *rows) {
    absl::StatusOr<DriftEvidence> evidence = DecodeEvidence(row.evidence);
    if (!evidence.ok() && skip_undecodable) continue;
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
