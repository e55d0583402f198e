#ifndef GYROCOMP_SERVER_HTTP_VALIDATION_FIGURES_H_
#define GYROCOMP_SERVER_HTTP_VALIDATION_FIGURES_H_

#include "absl/status/statusor.h"
#include "nlohmann/json_fwd.hpp"

namespace gyrocomp {

// The model card's plots of the training's own validation records, drawn
// from the stored training report alone (its "validation_traces",
// core/train/validation_trace_json.h), so they need no upload and use no
// data GetModel's report_json does not carry.
//
// Returns an array with one object per trace, in the report's order:
//   {"index", "name", "num_samples", "samples_per_point", "points",
//    "figures": {"bias", "drift", "allan"}}
// the figures SVG documents of core/plot/report_figures.h with charts
// "trace-bias-<n>", "trace-drift-<n>", "trace-allan-<n>" (n the position in
// the array): raw vs compensated bias and the predicted drift (block means,
// as stored), and the held-out score's Allan deviation before and after on
// log-log axes. An empty array for a report without traces (stored before
// they were recorded, or not an object); INVALID_ARGUMENT naming the trace
// and field when the traces do not parse. Thread-safe.
absl::StatusOr<nlohmann::json> ValidationFiguresJson(const nlohmann::json& report);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_HTTP_VALIDATION_FIGURES_H_
