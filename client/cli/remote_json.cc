#include "client/cli/remote_json.h"

#include <optional>

#include "client/cli/noise_output.h"

namespace gyrocomp::cli {
namespace {

nlohmann::json Optional(const std::optional<double>& v) {
  return v.has_value() ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

std::string TimeText(absl::Time t) {
  return absl::FormatTime("%Y-%m-%dT%H:%M:%E6SZ", t, absl::UTCTimeZone());
}

nlohmann::json ToJson(const TrainResult& r) {
  nlohmann::json sweep = nlohmann::json::array();
  for (const SweepRow& row : r.sweep) {
    sweep.push_back({{"hidden", row.hidden},
                     {"train_rmse_hz", row.train_rmse_hz},
                     {"test_rmse_hz", row.test_rmse_hz},
                     {"heldout_ratio", row.heldout_ratio}});
  }
  return {{"serial", r.serial},
          {"version", r.version},
          {"layer_sizes", r.layer_sizes},
          {"architecture", r.architecture},
          {"recipe", r.recipe},
          {"ensemble_size", r.ensemble_size},
          {"epochs", r.epochs},
          {"train_rmse_hz", r.train_rmse_hz},
          {"test_rmse_hz", r.test_rmse_hz},
          {"heldout_ratio", r.heldout_ratio},
          {"sweep", sweep},
          {"data_fingerprint", r.data_fingerprint},
          {"num_records", r.num_records},
          {"num_samples", r.num_samples},
          {"glitches_replaced", r.glitches_replaced},
          {"hops_found", r.hops_found},
          {"modes_tracked", r.modes_tracked},
          {"confidence_scale", r.confidence_scale},
          {"confidence_coverage", r.confidence_coverage},
          {"confidence_samples", r.confidence_samples},
          {"alias_set", r.alias_set},
          {"elapsed_s", r.elapsed_s}};
}

nlohmann::json ToJson(const EvaluatedRecord& r, const UnitsChoice& units) {
  const bool deg = units.deg_per_h && units.scale.has_value();
  nlohmann::json allan = nlohmann::json::array();
  for (const AllanComparison& p : r.allan) {
    nlohmann::json point = {{"tau_s", p.tau_s},
                            {"adev_before_hz", p.adev_before_hz},
                            {"adev_after_hz", p.adev_after_hz},
                            {"num_terms", p.num_terms}};
    if (deg) {
      point["adev_before_deg_per_h"] = units.scale->DegPerHour(p.adev_before_hz);
      point["adev_after_deg_per_h"] = units.scale->DegPerHour(p.adev_after_hz);
    }
    allan.push_back(std::move(point));
  }
  nlohmann::json j = {{"name", r.name},
                      {"num_samples", r.num_samples},
                      {"sample_period_s", r.sample_period_s},
                      {"std_before_hz", r.std_before_hz},
                      {"std_after_hz", r.std_after_hz},
                      {"ratio", r.ratio},
                      {"num_steps", r.num_steps},
                      {"step_rmse_hz", r.step_rmse_hz},
                      {"stability_10s_before_hz", Optional(r.stability_10s_before_hz)},
                      {"stability_10s_after_hz", Optional(r.stability_10s_after_hz)},
                      {"stability_100s_before_hz", Optional(r.stability_100s_before_hz)},
                      {"stability_100s_after_hz", Optional(r.stability_100s_after_hz)},
                      {"allan", allan}};
  AddNoiseJson(SummarizeNoise(r), units, &j);
  return j;
}

nlohmann::json ToJson(const EvaluateResult& r, const UnitsChoice& units) {
  nlohmann::json records = nlohmann::json::array();
  for (const EvaluatedRecord& rec : r.records) records.push_back(ToJson(rec, units));
  return {{"serial", r.serial},
          {"version", r.version},
          {"records", records},
          {"overall", ToJson(r.overall, units)}};
}

nlohmann::json ToJson(const ModelInfo& m) {
  return {{"serial", m.serial},
          {"version", m.version},
          {"recipe", m.recipe},
          {"data_fingerprint", m.data_fingerprint},
          {"station", m.station},
          {"notes", m.notes},
          {"parent_version",
           m.parent_version == 0 ? nlohmann::json(nullptr) : nlohmann::json(m.parent_version)},
          {"created_at", TimeText(m.created_at)},
          {"model_size_bytes", m.model_size_bytes}};
}

nlohmann::json ToJson(const GyroSummary& g) {
  return {{"serial", g.serial},
          {"num_versions", g.num_versions},
          {"latest_version", g.latest_version},
          {"created_at", TimeText(g.created_at)}};
}

nlohmann::json ToJson(const AliasBinding& a) {
  return {{"alias", a.alias}, {"version", a.version}, {"updated_at", TimeText(a.updated_at)}};
}

nlohmann::json ToJson(const AliasMove& e) {
  auto version_or_null = [](std::int64_t v) {
    return v == 0 ? nlohmann::json(nullptr) : nlohmann::json(v);
  };
  return {{"id", e.id},
          {"serial", e.serial},
          {"alias", e.alias},
          {"from_version", version_or_null(e.from_version)},
          {"to_version", version_or_null(e.to_version)},
          {"actor", e.actor},
          {"at", TimeText(e.at)}};
}

nlohmann::json ToJson(const CompensateStreamInfo& s) {
  nlohmann::json j = {{"serial", s.serial},
                      {"version", s.version},
                      {"resolved_from", s.resolved_from},
                      {"recipe", s.recipe},
                      {"sample_period_s", s.sample_period_s},
                      {"has_confidence", s.has_confidence}};
  if (s.scale_factor_hz_per_deg_per_h > 0.0) {
    j["scale_factor_hz_per_deg_per_h"] = s.scale_factor_hz_per_deg_per_h;
  }
  if (s.shadow_version != 0) {
    j["shadow_version"] = s.shadow_version;
    j["shadow_resolved_from"] = s.shadow_resolved_from;
  }
  return j;
}

}  // namespace gyrocomp::cli
