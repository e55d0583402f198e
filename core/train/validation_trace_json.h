#ifndef GYROCOMP_CORE_TRAIN_VALIDATION_TRACE_JSON_H_
#define GYROCOMP_CORE_TRAIN_VALIDATION_TRACE_JSON_H_

#include <vector>

#include "absl/status/statusor.h"
#include "core/train/validation_trace.h"
#include "nlohmann/json.hpp"

namespace gyrocomp {

// The training report's "validation_traces" (report_json.h): an array with
// one object per ValidationTrace, its fields under the same names:
//   {"name", "index", "num_samples", "samples_per_point",
//    "t_s": [...], "bias_hz": [...], "compensated_bias_hz": [...],
//    "predicted_drift_hz": [...],            (one length: the points)
//    "tau_s": [...], "adev_before_hz": [...], "adev_after_hz": [...]}
//                                            (one length: the Allan taus)
// The numbers are the trace's as they are (rounded already: written and
// read back they are the same doubles).
nlohmann::json ValidationTracesToJson(const std::vector<ValidationTrace>& traces);

// The traces of a report's "validation_traces" value. INVALID_ARGUMENT
// naming the trace and field when it is not an array of such objects
// (a field missing or not of its type, a number not finite, series of
// different lengths).
absl::StatusOr<std::vector<ValidationTrace>> ValidationTracesFromJson(const nlohmann::json& j);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_VALIDATION_TRACE_JSON_H_
