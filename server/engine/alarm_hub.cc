#include "server/engine/alarm_hub.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "absl/strings/match.h"

namespace gyrocomp {

AlarmHub::AlarmHub(std::size_t history) : history_(std::max<std::size_t>(history, 1)) {}

StreamAlarm AlarmHub::Publish(const std::string& serial, std::int64_t version,
                              const std::string& peer, const DriftAlarmEvent& event) {
  StreamAlarm alarm;
  alarm.serial = serial;
  alarm.version = version;
  alarm.peer = peer;
  alarm.event = event;
  alarm.at_unix_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
  std::vector<std::shared_ptr<Subscriber>> targets;
  {
    std::lock_guard<std::mutex> lock(mu_);
    alarm.id = next_id_++;
    recent_.push_back(alarm);
    if (recent_.size() > history_) recent_.pop_front();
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

std::vector<StreamAlarm> AlarmHub::Recent(const std::string& serial_prefix,
                                          std::size_t limit) const {
  std::vector<StreamAlarm> out;
  std::lock_guard<std::mutex> lock(mu_);
  for (auto it = recent_.rbegin(); it != recent_.rend() && out.size() < limit; ++it) {
    if (absl::StartsWith(it->serial, serial_prefix)) out.push_back(*it);
  }
  return out;
}

std::map<std::string, AlarmHub::SerialCounts> AlarmHub::Counts() const {
  std::lock_guard<std::mutex> lock(mu_);
  return counts_;
}

}  // namespace gyrocomp
