#ifndef GYROCOMP_SERVER_ENGINE_ALARM_HUB_H_
#define GYROCOMP_SERVER_ENGINE_ALARM_HUB_H_

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "core/live/drift_monitor.h"
#include "registry/model_registry.h"
#include "server/engine/background_writer.h"

namespace gyrocomp {

// A drift alarm raised (or cleared) by one Compensate stream's DriftMonitor.
struct StreamAlarm {
  std::int64_t id = 0;          // the registry's, 1, 2, ...; 0 when not stored
  std::int64_t at_unix_ms = 0;  // when the server saw it
  std::string serial;
  std::int64_t version = 0;  // the model version the stream runs
  std::string peer;          // the stream's client (ClientIdentity)
  DriftAlarmEvent event;
  std::string store_error;  // why it was not stored (id 0); empty when stored
};

// Where the server's drift alarms go (docs/API.md "Monitoring service"):
// each is counted per serial at once (raises, and open streams alarmed now,
// for the metrics), stored in the registry with its evidence by a
// background writer (so replicas and restarts share them, and a Compensate
// stream never waits for the registry), and then handed, with its id, to
// the subscribers whose serial prefix matches (WatchAlarms and the server's
// log). A subscriber of Scope::kFleet also gets the alarms other servers on
// the same registry stored: while one exists, every writer round (each
// retry interval, 2 s by default) reads the registry's newest
// kFleetPollLimit alarms and hands on those not seen yet, in id order. A write that fails
// UNAVAILABLE is tried again at the next rounds (kStoreAttempts in all); an alarm that still cannot
// be stored reaches the subscribers with id 0 and store_error.
//
// Thread-safe. Subscriber callbacks run on the writer thread, in publishing
// order (except that an alarm whose write is tried again comes after those
// stored meanwhile), under no lock of the hub's, and must not block.
class AlarmHub {
 public:
  static constexpr int kStoreAttempts = 3;

  // REQUIRES: registry outlives the hub; retry_interval > 0 (the pause
  // before another attempt at an UNAVAILABLE write).
  explicit AlarmHub(ModelRegistry* registry, absl::Duration retry_interval = absl::Seconds(2));
  // Stores and delivers what is queued (one attempt each), then stops.
  ~AlarmHub() = default;
  AlarmHub(const AlarmHub&) = delete;
  AlarmHub& operator=(const AlarmHub&) = delete;

  // Stamps the time, counts it and queues it for storing and delivery. Does
  // not wait for the registry.
  void Publish(const std::string& serial, std::int64_t version, const std::string& peer,
               const DriftAlarmEvent& event);
  // Waits until every alarm published before the call has been offered to
  // the registry at least once, and delivered unless it is to be tried
  // again. The store error of the round that ended the wait, else OK; OK at
  // once when earlier rounds had offered them all (an alarm given up on
  // reaches subscribers with id 0 either way).
  absl::Status Flush();
  // A stream whose alarm was raised ended: it no longer counts as alarmed.
  void StreamEnded(const std::string& serial);

  // Whose alarms a subscriber gets: this server's streams', or every
  // alarm stored in the registry from about the subscription on (this
  // server's at once, other servers' within a writer round of their store;
  // a burst of more than kFleetPollLimit alarms elsewhere within one round
  // reaches it cut to the newest kFleetPollLimit).
  enum class Scope { kThisServer, kFleet };
  static constexpr int kFleetPollLimit = 1000;

  // Calls `on_alarm` for every later alarm of `scope` whose serial starts
  // with `serial_prefix` until the returned handle is destroyed
  // (destruction waits for a callback that is running).
  class Subscription;
  std::unique_ptr<Subscription> Subscribe(std::string serial_prefix,
                                          std::function<void(const StreamAlarm&)> on_alarm,
                                          Scope scope = Scope::kThisServer);

  // Flush(), then the registry's alarms whose serial starts with
  // serial_prefix, newest first, at most `limit` (1..1000;
  // ModelRegistry::ListAlarms errors; a store error of Flush() is not one).
  absl::StatusOr<std::vector<StreamAlarm>> Recent(const std::string& serial_prefix,
                                                  int limit) const;

  struct SerialCounts {
    std::int64_t raised = 0;           // alarms raised since the server started
    std::int64_t alarmed_streams = 0;  // open streams alarmed now
  };
  std::map<std::string, SerialCounts> Counts() const;

 private:
  struct Queued {
    StreamAlarm alarm;
    int attempts = 0;
  };
  // One writer round: stores what is queued, re-queues what should be tried
  // again, delivers the rest.
  absl::Status Round();
  // Hands `alarm` to the matching subscribers: all scopes when it is this
  // server's, kFleet only otherwise.
  void Deliver(const StreamAlarm& alarm, bool from_this_server);
  // The kFleet part of a round (writer thread only): the registry's alarms
  // not seen yet, to the kFleet subscribers. The first poll after a kFleet
  // subscriber appears only notes what is there.
  void PollFleet();
  // The registry's alarms as Recent() gives them, without the Flush();
  // skip_undecodable leaves out a row whose evidence does not decode
  // instead of failing with DATA_LOSS.
  absl::StatusOr<std::vector<StreamAlarm>> ReadStored(const std::string& serial_prefix, int limit,
                                                      bool skip_undecodable) const;

  struct Subscriber {
    Scope scope = Scope::kThisServer;
    std::string prefix;
    std::function<void(const StreamAlarm&)> on_alarm;
    std::mutex calling;  // held while on_alarm runs
  };

  ModelRegistry* registry_;
  mutable std::mutex mu_;
  std::map<std::string, SerialCounts> counts_;
  std::vector<std::shared_ptr<Subscriber>> subscribers_;
  std::deque<Queued> queue_;
  // Writer thread only: ids of stored alarms already handed on (or there
  // before the fleet watch started), for PollFleet.
  bool fleet_watching_ = false;
  std::set<std::int64_t> fleet_seen_;
  // Declared after what its rounds read, so it stops first.
  mutable BackgroundWriter writer_;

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
