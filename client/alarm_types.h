#ifndef GYROCOMP_CLIENT_ALARM_TYPES_H_
#define GYROCOMP_CLIENT_ALARM_TYPES_H_

#include <cstdint>
#include <string>

#include "absl/time/time.h"
#include "core/live/drift_monitor.h"

namespace gyrocomp {

// A drift alarm of a Compensate stream (gyrocomp.v1.DriftAlarm): the
// evidence is core's (core/live/drift_monitor.h).
struct DriftAlarmInfo {
  std::int64_t id = 0;  // the registry's, the same on every replica (0: not stored)
  absl::Time at = absl::UnixEpoch();
  std::string serial;
  std::int64_t version = 0;  // the model version the stream ran
  std::string peer;          // the stream's client
  bool raised = false;       // false: cleared
  DriftEvidence evidence;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_ALARM_TYPES_H_
