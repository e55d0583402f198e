#include "core/metrics/noise_json.h"

namespace gyrocomp {
namespace {

nlohmann::json TermJson(const NoiseTermSpec& spec, const NoiseTerm& t,
                        const std::optional<ScaleFactor>& deg_per_h) {
  nlohmann::json j = {{"identified", t.identified},
                      {spec.hz_key, t.value},
                      {"relative_uncertainty", t.relative_uncertainty},
                      {"tau_min_s", t.tau_min_s},
                      {"tau_max_s", t.tau_max_s},
                      {"num_points", t.num_points}};
  if (deg_per_h.has_value()) j[spec.deg_key] = spec.to_deg(*deg_per_h, t.value);
  return j;
}

nlohmann::json CoefficientsJson(const NoiseCoefficients& c,
                                const std::optional<ScaleFactor>& deg_per_h) {
  nlohmann::json j = nlohmann::json::object();
  for (const NoiseTermSpec& spec : NoiseTermSpecs()) {
    j[spec.key] = TermJson(spec, c.*spec.member, deg_per_h);
  }
  return j;
}

nlohmann::json DegOrNull(const std::optional<double>& hz, const ScaleFactor& s) {
  return hz.has_value() ? nlohmann::json(s.DegPerHour(*hz)) : nlohmann::json(nullptr);
}

}  // namespace

const std::vector<NoiseTermSpec>& NoiseTermSpecs() {
  static const std::vector<NoiseTermSpec> terms = {
      {"angle_random_walk", "angle random walk N", "Hz*sqrt(s)", "value_hz_sqrt_s", "deg/sqrt(h)",
       "value_deg_per_sqrt_h",
       [](const ScaleFactor& s, double v) { return s.ArwDegPerSqrtHour(v); },
       &NoiseCoefficients::angle_random_walk},
      {"bias_instability", "bias instability B", "Hz", "value_hz", "deg/h", "value_deg_per_h",
       [](const ScaleFactor& s, double v) { return s.DegPerHour(v); },
       &NoiseCoefficients::bias_instability},
      {"rate_random_walk", "rate random walk K", "Hz/sqrt(s)", "value_hz_per_sqrt_s",
       "deg/h/sqrt(h)", "value_deg_per_h_per_sqrt_h",
       [](const ScaleFactor& s, double v) { return s.RrwDegPerHourPerSqrtHour(v); },
       &NoiseCoefficients::rate_random_walk},
      {"rate_ramp", "rate ramp R", "Hz/s", "value_hz_per_s", "deg/h/h", "value_deg_per_h_per_h",
       [](const ScaleFactor& s, double v) { return s.RampDegPerHourPerHour(v); },
       &NoiseCoefficients::rate_ramp},
  };
  return terms;
}

void AddNoiseJson(const NoiseSummary& s, const std::optional<ScaleFactor>& deg_per_h,
                  nlohmann::json* out) {
  (*out)["noise_before"] = CoefficientsJson(s.before, deg_per_h);
  (*out)["noise_after"] = CoefficientsJson(s.after, deg_per_h);
  if (!deg_per_h.has_value()) return;
  const ScaleFactor& sf = *deg_per_h;
  (*out)["scale_factor_hz_per_deg_per_h"] = sf.hz_per_deg_per_h();
  (*out)["std_before_deg_per_h"] = sf.DegPerHour(s.std_before_hz);
  (*out)["std_after_deg_per_h"] = sf.DegPerHour(s.std_after_hz);
  (*out)["step_rmse_deg_per_h"] = sf.DegPerHour(s.step_rmse_hz);
  (*out)["stability_10s_before_deg_per_h"] = DegOrNull(s.stability_10s_before_hz, sf);
  (*out)["stability_10s_after_deg_per_h"] = DegOrNull(s.stability_10s_after_hz, sf);
  (*out)["stability_100s_before_deg_per_h"] = DegOrNull(s.stability_100s_before_hz, sf);
  (*out)["stability_100s_after_deg_per_h"] = DegOrNull(s.stability_100s_after_hz, sf);
}

NoiseCoefficients NoiseCoefficientsFromJson(const nlohmann::json& j) {
  NoiseCoefficients c;
  if (!j.is_object()) return c;
  for (const NoiseTermSpec& spec : NoiseTermSpecs()) {
    if (!j.contains(spec.key) || !j[spec.key].is_object()) continue;
    const nlohmann::json& t = j[spec.key];
    NoiseTerm& term = c.*spec.member;
    term.identified = t.value("identified", false);
    term.value = t.value(spec.hz_key, 0.0);
    term.relative_uncertainty = t.value("relative_uncertainty", 0.0);
    term.tau_min_s = t.value("tau_min_s", 0.0);
    term.tau_max_s = t.value("tau_max_s", 0.0);
    term.num_points = t.value("num_points", 0);
  }
  return c;
}

}  // namespace gyrocomp
