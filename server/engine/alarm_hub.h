#ifndef GYROCOMP_SERVER_ENGINE_ALARM_HUB_H_
#define GYROCOMP_SERVER_ENGINE_ALARM_HUB_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/live/drift_monitor.h"
#include "registry/model_registry.h"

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

// Where the server's drift alarms go (docs/API.md "Monitoring service"):
// each is stored in the registry with its evidence (so replicas and restarts
// share them), counted per serial (raises, and open streams alarmed now, for
// the metrics), and handed to the subscribers whose serial prefix matches
// (WatchAlarms; this server's alarms only).
//
// Thread-safe. Subscriber callbacks run on the publishing thread, under no
// lock of the hub's, and must not block.
class AlarmHub {
 public:
  // REQUIRES: registry outlives the hub.
  explicit AlarmHub(ModelRegistry* registry) : registry_(registry) {}

  // Stamps the time, stores it (its id is the registry's) and notifies
  // matching subscribers, also when storing failed (then id 0 and
  // *stored, when given, says why).
  StreamAlarm Publish(const std::string& serial, std::int64_t version, const std::string& peer,
                      const DriftAlarmEvent& event, absl::Status* stored = nullptr);
  // A stream whose alarm was raised ended: it no longer counts as alarmed.
  void StreamEnded(const std::string& serial);

  // Calls `on_alarm` for every later alarm whose serial starts with
  // `serial_prefix` until the returned handle is destroyed (destruction
  // waits for a callback that is running).
  class Subscription;
  std::unique_ptr<Subscription> Subscribe(std::string serial_prefix,
                                          std::function<void(const StreamAlarm&)> on_alarm);

  // The registry's alarms whose serial starts with serial_prefix, newest
  // first, at most `limit` (1..1000; ModelRegistry::ListAlarms errors).
  absl::StatusOr<std::vector<StreamAlarm>> Recent(const std::string& serial_prefix,
                                                  int limit) const;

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

  ModelRegistry* registry_;
  mutable std::mutex mu_;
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
