#ifndef GYROCOMP_SERVER_ENGINE_REPORT_JSON_H_
#define GYROCOMP_SERVER_ENGINE_REPORT_JSON_H_

#include <string>

#include "core/train/fit.h"

namespace gyrocomp {

// The training report as stored in the registry: a JSON object with the
// FitReport's fields under the same names (units in the names, Hz).
std::string FitReportToJson(const FitReport& report);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_REPORT_JSON_H_
