#ifndef GYROCOMP_SERVER_ENGINE_ALARM_EVIDENCE_H_
#define GYROCOMP_SERVER_ENGINE_ALARM_EVIDENCE_H_

#include <string>

#include "absl/status/statusor.h"
#include "core/live/drift_monitor.h"

namespace gyrocomp {

// A drift alarm's evidence as the registry keeps it (StoredAlarm::evidence):
// "key=value" pairs separated by single spaces, in DriftEvidence's field
// order, numbers as the shortest decimal that reads back exactly
// (core/data/format_double.h), e.g.
//   "window_start_t_s=0 window_end_t_s=540 blocks=8 gain=0.236 ..."
// Readable in SQL, exact through a decode.
std::string EncodeEvidence(const DriftEvidence& evidence);

// The inverse. Unknown keys are ignored and missing ones stay 0, so that
// text written by another server version still decodes; DATA_LOSS for a
// pair that is not key=number.
absl::StatusOr<DriftEvidence> DecodeEvidence(const std::string& text);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_ALARM_EVIDENCE_H_
