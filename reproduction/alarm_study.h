#ifndef GYROCOMP_REPRODUCTION_ALARM_STUDY_H_
#define GYROCOMP_REPRODUCTION_ALARM_STUDY_H_

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/live/drift_monitor.h"
#include "sim/scenario.h"

namespace gyrocomp {

// The drift alarms' detection study (docs/RELIABILITY.md "Drift alarms"):
// per simulated gyro, a model of the default recipe is trained on six
// healthy records (seeds 1-2 of each scenario), then
//   - a healthy day streams through it: four 6-hour records in turn
//     (start-up, mode hops, current steps, mode hops; 10 events in each warm
//     one), counting the alarms raised (each is a false alarm);
//   - the aged gyro (sim/ageing.h) streams one record of each scenario
//     (1 h), counting whether and when an alarm is raised.
// Each stream runs the live path (RunLive, what a Compensate stream
// answers) into a fresh DriftMonitor, as the server does.
struct AlarmStudyOptions {
  int gyros = 20;
  std::string serial_prefix = "AGEING-";  // serials prefix + 0001, 0002, ...
  double healthy_record_hours = 6.0;
  int healthy_events = 10;
  double aged_record_hours = 1.0;
  double coupling_change = 0.3;
  double monitor_gain_drift_per_h = 0.0;
  double detect_within_s = 1800.0;
  std::uint64_t first_seed = 901;  // fresh records; training uses 1-2
  DriftMonitorOptions monitor;
};

struct AgedStream {
  sim::Scenario scenario;
  bool detected = false;      // an alarm within detect_within_s
  double detection_s = -1.0;  // stream time of the first alarm, -1: none
  double gain = 0.0;          // the raising window's gain (or the last one)
};

struct AlarmStudyGyro {
  std::string serial;
  int healthy_alarms = 0;  // false alarms over the healthy day
  double healthy_hours = 0.0;
  double healthy_max_abs_gain = 0.0;  // over evaluations with se < 0.05
  std::vector<AgedStream> aged;       // one per scenario
};

struct AlarmStudy {
  std::vector<AlarmStudyGyro> gyros;
  int healthy_alarms = 0;
  double healthy_hours = 0.0;
  int aged_streams = 0;
  int aged_detected = 0;
  // Detected aged streams per scenario (sim::Scenario order), of gyros each.
  std::array<int, 3> aged_detected_by_scenario{};
};

// REQUIRES: options.gyros >= 1. on_status gets a line per gyro.
absl::StatusOr<AlarmStudy> RunAlarmStudy(
    const AlarmStudyOptions& options,
    const std::function<void(const std::string&)>& on_status = nullptr);

}  // namespace gyrocomp

#endif  // GYROCOMP_REPRODUCTION_ALARM_STUDY_H_
