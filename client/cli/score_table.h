#ifndef GYROCOMP_CLIENT_CLI_SCORE_TABLE_H_
#define GYROCOMP_CLIENT_CLI_SCORE_TABLE_H_

// The per-record score table of `gyrocomp score` and `gyrocomp evaluate`:
// one row per record, Hz and/or deg/h columns as chosen.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "client/cli/table.h"
#include "client/cli/units_flags.h"

namespace gyrocomp::cli {

// The unit systems of a table: (column suffix, divisor from Hz).
inline std::vector<std::pair<std::string, double>> UnitSystems(const UnitsChoice& units) {
  std::vector<std::pair<std::string, double>> systems;
  if (units.hz) systems.emplace_back("hz", 1.0);
  if (units.deg_per_h && units.scale) {
    systems.emplace_back("deg_h", units.scale->hz_per_deg_per_h());
  }
  return systems;
}

inline std::vector<std::string> ScoreHeader(const UnitsChoice& units) {
  std::vector<std::string> h = {"record", "samples"};
  for (const auto& system : UnitSystems(units)) {
    h.push_back("std_before_" + system.first);
    h.push_back("std_after_" + system.first);
  }
  h.push_back("after/before");
  for (const auto& system : UnitSystems(units)) {
    h.push_back("step_rmse_" + system.first);
    h.push_back("stab_10s before/after " + system.first);
    h.push_back("stab_100s before/after " + system.first);
  }
  return h;
}

inline std::string ScaledCell(const std::optional<double>& v, double scale) {
  return v ? Sci(*v / scale, 4) : "-";
}

// Any score with the fields of core RecordScore (the client's
// EvaluatedRecord has the same names).
template <typename Score>
std::vector<std::string> ScoreRow(const std::string& name, const Score& s,
                                  const UnitsChoice& units) {
  std::vector<std::string> row = {name, std::to_string(s.num_samples)};
  for (const auto& system : UnitSystems(units)) {
    row.push_back(Sci(s.std_before_hz / system.second, 4));
    row.push_back(Sci(s.std_after_hz / system.second, 4));
  }
  row.push_back(Percent(s.ratio));
  for (const auto& system : UnitSystems(units)) {
    const double scale = system.second;
    row.push_back(Sci(s.step_rmse_hz / scale, 4));
    row.push_back(ScaledCell(s.stability_10s_before_hz, scale) + " / " +
                  ScaledCell(s.stability_10s_after_hz, scale));
    row.push_back(ScaledCell(s.stability_100s_before_hz, scale) + " / " +
                  ScaledCell(s.stability_100s_after_hz, scale));
  }
  return row;
}

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_SCORE_TABLE_H_
