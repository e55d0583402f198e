#include "client/cli/score_output.h"

#include <map>

#include "client/cli/table.h"

namespace gyrocomp::cli {
namespace {

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json AdevJson(const std::vector<AllanPoint>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const AllanPoint& p : points) out.push_back({{"tau_s", p.tau_s}, {"adev_hz", p.adev_hz}});
  return out;
}

template <typename Score>
nlohmann::json CommonJson(const Score& s) {
  return {
      {"num_samples", s.num_samples},
      {"std_before_hz", s.std_before_hz},
      {"std_after_hz", s.std_after_hz},
      {"ratio", s.ratio},
      {"step_rmse_hz", s.step_rmse_hz},
      {"stability_10s_before_hz", Optional(s.stability_10s_before_hz)},
      {"stability_10s_after_hz", Optional(s.stability_10s_after_hz)},
      {"stability_100s_before_hz", Optional(s.stability_100s_before_hz)},
      {"stability_100s_after_hz", Optional(s.stability_100s_after_hz)},
      {"adev_before", AdevJson(s.adev_before)},
      {"adev_after", AdevJson(s.adev_after)},
  };
}

std::string Cell(const std::optional<double>& v) { return v ? Sci(*v, 4) : "-"; }

template <typename Score>
std::vector<std::string> Row(const std::string& name, const Score& s) {
  return {name,
          Sci(s.std_before_hz, 4),
          Sci(s.std_after_hz, 4),
          Percent(s.ratio),
          Sci(s.step_rmse_hz, 4),
          Cell(s.stability_10s_before_hz) + " / " + Cell(s.stability_10s_after_hz),
          Cell(s.stability_100s_before_hz) + " / " + Cell(s.stability_100s_after_hz)};
}

}  // namespace

nlohmann::json ScoreJson(const RecordScore& score) { return CommonJson(score); }

nlohmann::json OverallJson(const OverallScore& score) {
  nlohmann::json j = CommonJson(score);
  j["num_records"] = score.num_records;
  return j;
}

nlohmann::json EvaluationJson(const Evaluation& evaluation) {
  nlohmann::json records = nlohmann::json::array();
  for (const RecordEvaluation& r : evaluation.records) {
    nlohmann::json j = ScoreJson(r.score);
    j["name"] = r.name;
    j["glitches_replaced"] = r.glitches_replaced;
    records.push_back(std::move(j));
  }
  return {{"records", records}, {"overall", OverallJson(evaluation.overall)}};
}

void PrintEvaluation(std::ostream& out, const Evaluation& evaluation) {
  Table table({"record", "std_before_hz", "std_after_hz", "ratio", "step_rmse_hz",
               "stab_10s before/after", "stab_100s before/after"});
  for (const RecordEvaluation& r : evaluation.records) table.AddRow(Row(r.name, r.score));
  table.AddRow(Row("overall", evaluation.overall));
  table.Print(out);

  const OverallScore& o = evaluation.overall;
  std::map<double, std::pair<double, double>> adev;
  for (const AllanPoint& p : o.adev_before) adev[p.tau_s].first = p.adev_hz;
  for (const AllanPoint& p : o.adev_after) adev[p.tau_s].second = p.adev_hz;
  out << "\nOverlapping Allan deviation (overall)\n";
  Table allan({"tau_s", "adev_before_hz", "adev_after_hz"});
  for (const auto& [tau, pair] : adev) {
    allan.AddRow({Sci(tau, 6), Sci(pair.first, 4), Sci(pair.second, 4)});
  }
  allan.Print(out);
}

}  // namespace gyrocomp::cli
