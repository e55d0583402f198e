#include "client/cli/score_output.h"

#include <map>

#include "client/cli/noise_output.h"
#include "client/cli/score_table.h"
#include "client/cli/table.h"

namespace gyrocomp::cli {
namespace {

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json AdevJson(const std::vector<AllanPoint>& points, const UnitsChoice& units) {
  nlohmann::json out = nlohmann::json::array();
  for (const AllanPoint& p : points) {
    nlohmann::json j = {{"tau_s", p.tau_s}, {"adev_hz", p.adev_hz}};
    if (units.deg_per_h && units.scale) j["adev_deg_per_h"] = units.scale->DegPerHour(p.adev_hz);
    out.push_back(std::move(j));
  }
  return out;
}

template <typename Score>
nlohmann::json CommonJson(const Score& s, const UnitsChoice& units) {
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
      {"adev_before", AdevJson(s.adev_before, units)},
      {"adev_after", AdevJson(s.adev_after, units)},
  };
  AddNoiseJson(SummarizeNoise(s), units, &j);
  return j;
}

}  // namespace

nlohmann::json ScoreJson(const RecordScore& score, const UnitsChoice& units) {
  return CommonJson(score, units);
}

nlohmann::json OverallJson(const OverallScore& score, const UnitsChoice& units) {
  nlohmann::json j = CommonJson(score, units);
  j["num_records"] = score.num_records;
  return j;
}

nlohmann::json EvaluationJson(const Evaluation& evaluation, const UnitsChoice& units) {
  nlohmann::json records = nlohmann::json::array();
  for (const RecordEvaluation& r : evaluation.records) {
    nlohmann::json j = ScoreJson(r.score, units);
    j["name"] = r.name;
    j["glitches_replaced"] = r.glitches_replaced;
    records.push_back(std::move(j));
  }
  return {{"records", records}, {"overall", OverallJson(evaluation.overall, units)}};
}

void PrintEvaluation(std::ostream& out, const Evaluation& evaluation, const UnitsChoice& units) {
  Table table(ScoreHeader(units));
  for (const RecordEvaluation& r : evaluation.records)
    table.AddRow(ScoreRow(r.name, r.score, units));
  table.AddRow(ScoreRow("overall", evaluation.overall, units));
  table.Print(out);

  const OverallScore& o = evaluation.overall;
  std::map<double, std::pair<double, double>> adev;
  for (const AllanPoint& p : o.adev_before) adev[p.tau_s].first = p.adev_hz;
  for (const AllanPoint& p : o.adev_after) adev[p.tau_s].second = p.adev_hz;
  out << "\nOverlapping Allan deviation (overall)\n";
  std::vector<std::string> allan_header = {"tau_s"};
  for (const auto& [unit, scale] : UnitSystems(units)) {
    allan_header.push_back("adev_before_" + unit);
    allan_header.push_back("adev_after_" + unit);
  }
  Table allan(allan_header);
  for (const auto& [tau, pair] : adev) {
    std::vector<std::string> row = {Sci(tau, 6)};
    for (const auto& [unit, scale] : UnitSystems(units)) {
      row.push_back(Sci(pair.first / scale, 4));
      row.push_back(Sci(pair.second / scale, 4));
    }
    allan.AddRow(std::move(row));
  }
  allan.Print(out);
  out << '\n';
  PrintNoiseTable(out, "Noise coefficients, IEEE Std 952 (overall)", SummarizeNoise(o), units);
}

}  // namespace gyrocomp::cli
