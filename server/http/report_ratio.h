#ifndef GYROCOMP_SERVER_HTTP_REPORT_RATIO_H_
#define GYROCOMP_SERVER_HTTP_REPORT_RATIO_H_

#include <optional>
#include <string_view>

namespace gyrocomp {

// The held-out ratio a stored training report names (its top-level
// "validation_ratio", FitReport::validation_ratio), or nullopt for a report
// without one (an imported model's may be empty) or one that is not a JSON
// object. The Fleet and Gyro pages show it for every version they list.
//
// Reads the text only as far as that key (a SAX pass that stops there):
// reports are written with sorted keys, so "validation_ratio" comes before
// the large "validation_traces" and a version's traces are not parsed for
// a listing. Text after the key is not checked. Thread-safe.
std::optional<double> ReportHeldoutRatio(std::string_view report_json);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_HTTP_REPORT_RATIO_H_
