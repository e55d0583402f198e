#ifndef GYROCOMP_CLIENT_CLI_REMOTE_JSON_H_
#define GYROCOMP_CLIENT_CLI_REMOTE_JSON_H_

// JSON shapes of the remote verbs' --json output (docs/CLI_REMOTE.md). Field
// names follow the protocol's; times are RFC 3339 UTC text; optional
// figures absent on the server are null.

#include <string>

#include "absl/time/time.h"
#include "client/cli/units_flags.h"
#include "client/compensate_stream.h"
#include "client/evaluate_types.h"
#include "client/registry_types.h"
#include "client/train_types.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {

std::string TimeText(absl::Time t);

nlohmann::json ToJson(const TrainResult& r);
// With deg/h chosen, std_*_deg_per_h, step_rmse_deg_per_h and the Allan
// points' adev_*_deg_per_h come beside the Hz keys; the noise coefficients
// as AddNoiseJson (client/cli/noise_output.h) writes them.
nlohmann::json ToJson(const EvaluatedRecord& r, const UnitsChoice& units = {});
nlohmann::json ToJson(const EvaluateResult& r, const UnitsChoice& units = {});
nlohmann::json ToJson(const ModelInfo& m);
nlohmann::json ToJson(const GyroSummary& g);
nlohmann::json ToJson(const AliasBinding& a);
nlohmann::json ToJson(const AliasMove& e);
nlohmann::json ToJson(const CompensateStreamInfo& s);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_REMOTE_JSON_H_
