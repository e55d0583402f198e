#ifndef GYROCOMP_SERVER_ENGINE_ALARM_HUB_H_
#define GYROCOMP_SERVER_ENGINE_ALARM_HUB_H_

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/live/drift_monitor.h"

namespace gyrocomp {

// A drift alarm raised (or cleared) by one Compensate stream's DriftMonitor.
struct StreamAlarm {
  std::int64_t id = 0;          // 1, 2, ... in the order the server saw them
  std::int64_t at_unix_ms = 0;  // when the server saw it
  std::string serial;
  std::int64_t version = 0;  // the model version the stream runs
  std::string peer;          // the stream's client (ClientIdentity)
  DriftAlarmEvent event;
};

// Where the server's drift alarms go (docs/API.md "Drift alarms"): it keeps
// the latest `history` of them, counts raises per serial and how many open
// streams of each serial are alarmed now (for the metrics), and hands each
// new one to the subscribers whose serial prefix matches (WatchAlarms).
//
// Thread-safe. Subscriber callbacks run on the publishing thread, under no
// lock of the hub's, and must not block.
class AlarmHub {
 public:
  explicit AlarmHub(std::size_t history = 1000);

  // Stamps id and time, keeps it and notifies matching subscribers.
  StreamAlarm Publish(const std::string& serial, std::int64_t version, const std::string& peer,
                      const DriftAlarmEvent& event);
  // A stream whose alarm was raised ended: it no longer counts as alarmed.
  void StreamEnded(const std::string& serial);

  // Calls `on_alarm` for every later alarm whose serial starts with
  // `serial_prefix` until the returned handle is destroyed (destruction
  // waits for a callback that is running).
  class Subscription;
  std::unique_ptr<Subscription> Subscribe(std::string serial_prefix,
                                          std::function<void(const StreamAlarm&)> on_alarm);

  // The kept alarms whose serial starts with serial_prefix, newest first,
  // at most `limit`.
  std::vector<StreamAlarm> Recent(const std::string& serial_prefix, std::size_t limit) const;

  struct SerialCounts {
    std::int64_t raised = 0;           // alarms raised since the server started
    std::int64_t alarmed_streams = 0;  // open streams alarmed now
  };
  std::map<std::string, SerialCounts> Counts() const;

 private:
  struct Subscriber {
    std::string prefix;
    std::function<void(const StreamAlarm&)> on_alarm;
    std::mutex calling;  // held while on_alarm runs
  };

  std::size_t history_;
  mutable std::mutex mu_;
  std::int64_t next_id_ = 1;
  std::deque<StreamAlarm> recent_;
  std::map<std::string, SerialCounts> counts_;
  std::vector<std::shared_ptr<Subscriber>> subscribers_;

 public:
  class Subscription {
   public:
    ~Subscription();
    Subscription(const Subscription&) = delete;
    Subscription& operator=(const Subscription&) = delete;

   private:
    friend class AlarmHub;
    Subscription(AlarmHub* hub, std::shared_ptr<Subscriber> subscriber)
        : hub_(hub), subscriber_(std::move(subscriber)) {}
    AlarmHub* hub_;
    std::shared_ptr<Subscriber> subscriber_;
  };
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_ALARM_HUB_H_
