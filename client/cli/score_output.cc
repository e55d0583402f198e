#include "client/cli/score_output.h"

#include <map>

#include "client/cli/noise_output.h"
#include "client/cli/score_table.h"
#include "client/cli/table.h"
#include "core/metrics/score_json.h"

namespace gyrocomp::cli {
namespace {

std::optional<ScaleFactor> DegPerHour(const UnitsChoice& units) {
  return units.deg_per_h ? units.scale : std::nullopt;
}

}  // namespace

nlohmann::json ScoreJson(const RecordScore& score, const UnitsChoice& units) {
  return gyrocomp::ScoreJson(score, DegPerHour(units));
}

nlohmann::json OverallJson(const OverallScore& score, const UnitsChoice& units) {
  return gyrocomp::OverallJson(score, DegPerHour(units));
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
