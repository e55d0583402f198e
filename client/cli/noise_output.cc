#include "client/cli/noise_output.h"

#include <cstdio>
#include <vector>

#include "client/cli/table.h"

namespace gyrocomp::cli {
namespace {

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
    for (const NoiseTermSpec& spec : NoiseTermSpecs()) {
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
  gyrocomp::AddNoiseJson(s, units.deg_per_h ? units.scale : std::nullopt, out);
}

}  // namespace gyrocomp::cli
