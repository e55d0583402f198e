#ifndef GYROCOMP_TESTS_TESTUTIL_DRIFT_ALARM_FIXTURES_H_
#define GYROCOMP_TESTS_TESTUTIL_DRIFT_ALARM_FIXTURES_H_

// What the drift-alarm tests over gRPC share: the tuning-set gyro, its
// healthy training records, its aged start-up, and a WatchAlarms reader.

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/data/record.h"
#include "gyrocomp/v1/monitoring.grpc.pb.h"
#include "sim/ageing.h"
#include "sim/simulator.h"

namespace gyrocomp::testing {

// Tuning-set gyro whose start-up, aged 30 %, alarms at 540 s
// (reproduction/alarm_study.h).
inline constexpr char kAgeingSerial[] = "AGEING-0001";

// Two healthy records of each scenario (seeds 1, 2) of kAgeingSerial.
inline std::vector<Record> AgeingTrainingRecords() {
  std::vector<Record> out;
  for (sim::Scenario s :
       {sim::Scenario::kStartup, sim::Scenario::kModeHop, sim::Scenario::kCurrentStep}) {
    for (std::uint64_t seed : {1, 2}) out.push_back(sim::Simulate(kAgeingSerial, s, seed)->record);
  }
  return out;
}

// A one-hour start-up of kAgeingSerial with its coupling changed by
// `coupling_change` (0.3: 30 % stronger).
inline Record AgedStartUp(double coupling_change, std::uint64_t seed) {
  sim::SimOptions o;
  o.duration_s = 3600.0;
  const sim::GyroParams p =
      sim::Aged(sim::ParamsForSerial(kAgeingSerial), {.coupling_change = coupling_change});
  return sim::SimulateGyro(p, sim::Scenario::kStartup, seed, o)->record;
}

// Collects WatchAlarms messages on a thread until stopped (cancelled).
class AlarmWatcher {
 public:
  AlarmWatcher(v1::Monitoring::Stub& stub, const std::string& prefix) {
    v1::WatchAlarmsRequest request;
    request.set_serial_prefix(prefix);
    reader_ = stub.WatchAlarms(&context_, request);
    thread_ = std::thread([this] {
      v1::DriftAlarm alarm;
      while (reader_->Read(&alarm)) {
        std::lock_guard<std::mutex> lock(mu_);
        alarms_.push_back(alarm);
      }
      status_ = reader_->Finish();
    });
  }
  ~AlarmWatcher() { Stop(); }
  AlarmWatcher(const AlarmWatcher&) = delete;
  AlarmWatcher& operator=(const AlarmWatcher&) = delete;

  // Waits up to `timeout` for at least n alarms; returns all received.
  std::vector<v1::DriftAlarm> WaitFor(
      std::size_t n, std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (alarms_.size() >= n) return alarms_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::lock_guard<std::mutex> lock(mu_);
    return alarms_;
  }
  // Cancels the watch and returns how it ended (CANCELLED when it was
  // still open).
  grpc::Status Stop() {
    if (thread_.joinable()) {
      context_.TryCancel();
      thread_.join();
    }
    return status_;
  }

 private:
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReader<v1::DriftAlarm>> reader_;
  std::thread thread_;
  std::mutex mu_;
  std::vector<v1::DriftAlarm> alarms_;
  grpc::Status status_;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_TESTUTIL_DRIFT_ALARM_FIXTURES_H_
