#include "client/cli/noise_output.h"

#include <cstdio>
#include <functional>
#include <vector>

#include "client/cli/table.h"

namespace gyrocomp::cli {
namespace {

// One coefficient: its name, its Hz and deg/h units, and how a value in the
// Hz unit becomes deg/h for a scale factor.
struct TermSpec {
  const char* key;
  const char* label;
  const char* hz_unit;
  const char* hz_key;
  const char* deg_unit;
  const char* deg_key;
  std::function<double(const ScaleFactor&, double)> to_deg;
  NoiseTerm NoiseCoefficients::*member;
};

const std::vector<TermSpec>& Terms() {
  static const std::vector<TermSpec> terms = {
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

std::string TermCell(const NoiseTerm& t, double value) {
  if (!t.identified) return "not identifiable";
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.4g +- %.1f %% (tau %.3g..%.3g s)", value,
                100.0 * t.relative_uncertainty, t.tau_min_s, t.tau_max_s);
  return buf;
}

std::string StabilityCell(const std::optional<double>& hz, double scale) {
  return hz.has_value() ? Sci(*hz / scale, 4) : "-";
}

nlohmann::json TermJson(const TermSpec& spec, const NoiseTerm& t, const UnitsChoice& units) {
  nlohmann::json j = {{"identified", t.identified},
                      {spec.hz_key, t.value},
                      {"relative_uncertainty", t.relative_uncertainty},
                      {"tau_min_s", t.tau_min_s},
                      {"tau_max_s", t.tau_max_s},
                      {"num_points", t.num_points}};
  if (units.deg_per_h && units.scale.has_value()) {
    j[spec.deg_key] = spec.to_deg(*units.scale, t.value);
  }
  return j;
}

nlohmann::json CoefficientsJson(const NoiseCoefficients& c, const UnitsChoice& units) {
  nlohmann::json j = nlohmann::json::object();
  for (const TermSpec& spec : Terms()) {
    j[spec.key] = TermJson(spec, c.*spec.member, units);
  }
  return j;
}

nlohmann::json DegOrNull(const std::optional<double>& hz, const ScaleFactor& s) {
  return hz.has_value() ? nlohmann::json(s.DegPerHour(*hz)) : nlohmann::json(nullptr);
}

}  // namespace

void PrintNoiseTable(std::ostream& out, const std::string& title, const NoiseSummary& s,
                     const UnitsChoice& units) {
  out << title << '\n';
  Table table({"figure", "unit", "before", "after"});
  struct System {
    bool deg;
    const char* stability_unit;
  };
  std::vector<System> systems;
  if (units.hz) systems.push_back({false, "Hz"});
  if (units.deg_per_h && units.scale.has_value()) {
    systems.push_back({true, "deg/h"});
  }
  for (const System& sys : systems) {
    const double scale = sys.deg ? units.scale->hz_per_deg_per_h() : 1.0;
    table.AddRow({"bias stability 10 s", sys.stability_unit,
                  StabilityCell(s.stability_10s_before_hz, scale),
                  StabilityCell(s.stability_10s_after_hz, scale)});
    table.AddRow({"bias stability 100 s", sys.stability_unit,
                  StabilityCell(s.stability_100s_before_hz, scale),
                  StabilityCell(s.stability_100s_after_hz, scale)});
    for (const TermSpec& spec : Terms()) {
      const NoiseTerm& b = s.before.*spec.member;
      const NoiseTerm& a = s.after.*spec.member;
      const auto value = [&](const NoiseTerm& t) {
        return sys.deg ? spec.to_deg(*units.scale, t.value) : t.value;
      };
      table.AddRow({spec.label, sys.deg ? spec.deg_unit : spec.hz_unit, TermCell(b, value(b)),
                    TermCell(a, value(a))});
    }
  }
  table.Print(out);
  if (units.scale.has_value()) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "scale factor %.6g Hz per deg/h (%.6g arcsec/pulse); ",
                  units.scale->hz_per_deg_per_h(), units.scale->arcsec_per_pulse());
    out << buf;
  }
  out << "+- is 1 sigma; tau is the range each term was read on\n";
}

void AddNoiseJson(const NoiseSummary& s, const UnitsChoice& units, nlohmann::json* out) {
  (*out)["noise_before"] = CoefficientsJson(s.before, units);
  (*out)["noise_after"] = CoefficientsJson(s.after, units);
  if (!units.deg_per_h || !units.scale.has_value()) return;
  const ScaleFactor& sf = *units.scale;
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
  for (const TermSpec& spec : Terms()) {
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

}  // namespace gyrocomp::cli
