#include "server/http/validation_figures.h"

#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/metrics/allan.h"
#include "core/plot/report_figures.h"
#include "core/train/validation_trace_json.h"
#include "nlohmann/json.hpp"

namespace gyrocomp {
namespace {

using nlohmann::json;

std::vector<AllanPoint> Curve(const std::vector<double>& tau_s, const std::vector<double>& adev) {
  std::vector<AllanPoint> out;
  for (std::size_t i = 0; i < tau_s.size(); ++i) {
    out.push_back({.averaging_factor = 0, .tau_s = tau_s[i], .adev_hz = adev[i], .num_terms = 0});
  }
  return out;
}

}  // namespace

absl::StatusOr<json> ValidationFiguresJson(const json& report) {
  json out = json::array();
  if (!report.is_object() || !report.contains("validation_traces")) return out;
  absl::StatusOr<std::vector<ValidationTrace>> traces =
      ValidationTracesFromJson(report["validation_traces"]);
  if (!traces.ok()) return traces.status();
  for (std::size_t k = 0; k < traces->size(); ++k) {
    const ValidationTrace& t = (*traces)[k];
    const std::string n = std::to_string(k);
    const std::string means = t.samples_per_point > 1
                                  ? absl::StrCat(" (means of ", t.samples_per_point, " samples)")
                                  : "";
    out.push_back(
        {{"index", t.index},
         {"name", t.name},
         {"num_samples", t.num_samples},
         {"samples_per_point", t.samples_per_point},
         {"points", t.t_s.size()},
         {"figures",
          {{"bias", BiasFigureSvg("trace-bias-" + n, "Held-out bias: " + t.name + means, t.t_s,
                                  t.bias_hz, t.compensated_bias_hz)},
           {"drift", DriftFigureSvg("trace-drift-" + n, "Predicted drift: " + t.name + means, t.t_s,
                                    t.bias_hz, t.predicted_drift_hz)},
           {"allan",
            AllanFigureSvg("trace-allan-" + n, "Allan deviation, held out: " + t.name,
                           Curve(t.tau_s, t.adev_before_hz), Curve(t.tau_s, t.adev_after_hz))}}}});
  }
  return out;
}

}  // namespace gyrocomp
