#include "core/metrics/score_json.h"

#include <utility>
#include <vector>

#include "core/metrics/noise_json.h"

namespace gyrocomp {
namespace {

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json AdevJson(const std::vector<AllanPoint>& points,
                        const std::optional<ScaleFactor>& deg_per_h) {
  nlohmann::json out = nlohmann::json::array();
  for (const AllanPoint& p : points) {
    nlohmann::json j = {{"tau_s", p.tau_s}, {"adev_hz", p.adev_hz}};
    if (deg_per_h.has_value()) j["adev_deg_per_h"] = deg_per_h->DegPerHour(p.adev_hz);
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json CommonJson(const ScoreFigures& s, const std::optional<ScaleFactor>& deg_per_h) {
  nlohmann::json j = {
      {"num_samples", s.num_samples},
      {"std_before_hz", s.std_before_hz},
      {"std_after_hz", s.std_after_hz},
      {"ratio", s.ratio},
      {"step_rmse_hz", s.step_rmse_hz},
      {"stability_10s_before_hz", Optional(s.stability_10s_before_hz)},
      {"stability_10s_after_hz", Optional(s.stability_10s_after_hz)},
      {"stability_100s_before_hz", Optional(s.stability_100s_before_hz)},
      {"stability_100s_after_hz", Optional(s.stability_100s_after_hz)},
      {"adev_before", AdevJson(s.adev_before, deg_per_h)},
      {"adev_after", AdevJson(s.adev_after, deg_per_h)},
  };
  AddNoiseJson(SummarizeNoise(s), deg_per_h, &j);
  return j;
}

}  // namespace

nlohmann::json ScoreJson(const RecordScore& score, const std::optional<ScaleFactor>& deg_per_h) {
  return CommonJson(score, deg_per_h);
}

nlohmann::json OverallJson(const OverallScore& score, const std::optional<ScaleFactor>& deg_per_h) {
  nlohmann::json j = CommonJson(score, deg_per_h);
  j["num_records"] = score.num_records;
  return j;
}

}  // namespace gyrocomp
