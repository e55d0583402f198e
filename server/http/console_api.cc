#include "server/http/console_api.h"

#include <algorithm>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "core/base/serial.h"
#include "core/data/csv.h"
#include "core/live/evaluate.h"
#include "core/metrics/score_json.h"
#include "core/metrics/series_comparison.h"
#include "core/metrics/units.h"
#include "core/plot/report_figures.h"
#include "nlohmann/json.hpp"
#include "registry/page_token.h"
#include "server/http/report_ratio.h"
#include "server/http/validation_figures.h"

namespace gyrocomp {
namespace {

using nlohmann::json;

constexpr int kDefaultGyroPage = 50;

std::string TimeText(absl::Time t) {
  return absl::FormatTime("%Y-%m-%dT%H:%M:%E6SZ", t, absl::UTCTimeZone());
}

json Nullable(const std::optional<std::int64_t>& v) { return v ? json(*v) : json(nullptr); }

// The held-out ratio a training report names (report_ratio.h), or null.
json HeldoutRatio(const std::string& report_json) {
  const std::optional<double> ratio = ReportHeldoutRatio(report_json);
  return ratio.has_value() ? json(*ratio) : json(nullptr);
}

json VersionJson(const ModelVersionInfo& m) {
  return {{"serial", m.serial},
          {"version", m.version},
          {"recipe", m.recipe},
          {"parent_version", Nullable(m.parent_version)},
          {"station", m.station},
          {"notes", m.notes},
          {"data_fingerprint", m.data_fingerprint},
          {"trained_at", TimeText(m.created_at)},
          {"model_size_bytes", m.model_size_bytes},
          {"heldout_ratio", HeldoutRatio(m.report_json)}};
}

json EventJson(const AliasEvent& e) {
  return {{"id", e.id},
          {"alias", e.alias},
          {"from_version", Nullable(e.from_version)},
          {"to_version", Nullable(e.to_version)},
          {"actor", e.actor},
          {"at", TimeText(e.at)}};
}

// A live shadow comparison as the model card shows it (the figures of
// CompareModels).
json ComparisonJson(const ShadowComparison& c) {
  const ComparisonSummary s = Summarize(c.sums, c.sample_period_s);
  json allan = json::array();
  for (const ComparisonPoint& p : s.allan) {
    allan.push_back({{"tau_s", p.tau_s},
                     {"primary_adev_hz", p.primary_adev_hz},
                     {"shadow_adev_hz", p.shadow_adev_hz}});
  }
  return {{"primary_version", c.primary_version},
          {"shadow_version", c.shadow_version},
          {"samples", s.samples},
          {"primary_std_hz", s.primary_std_hz},
          {"shadow_std_hz", s.shadow_std_hz},
          {"std_ratio", s.std_ratio},
          {"primary_flagged", s.primary_flagged},
          {"shadow_flagged", s.shadow_flagged},
          {"allan", allan},
          {"updated_at", TimeText(c.updated_at)}};
}

json AliasesJson(const std::vector<AliasInfo>& aliases) {
  json out = json::array();
  for (const AliasInfo& a : aliases) {
    out.push_back(
        {{"alias", a.alias}, {"version", a.version}, {"updated_at", TimeText(a.updated_at)}});
  }
  return out;
}

// A record's score as the CLI's --json writes it (core/metrics/score_json.h),
// in deg/h too when the gyro has a scale factor.
json RecordJson(const std::string& name, const RecordScore& s,
                const std::optional<ScaleFactor>& scale) {
  json out = ScoreJson(s, scale);
  out["name"] = name;
  out["sample_period_s"] = s.sample_period_s;
  return out;
}

// "latest", a decimal version, or an alias name.
absl::StatusOr<VersionSelection> ParseSelector(const std::string& selector) {
  if (selector.empty() || selector == "latest") return VersionSelection::Latest();
  std::int64_t version = 0;
  if (absl::SimpleAtoi(selector, &version)) {
    if (version < 1) return absl::InvalidArgumentError("version must be at least 1");
    return VersionSelection::Version(version);
  }
  if (absl::Status s = ValidateAlias(selector); !s.ok()) return s;
  return VersionSelection::Alias(selector);
}

}  // namespace

json ConsoleApi::Session(const Caller& caller) const {
  return {{"caller", caller.name},
          {"role", RoleName(caller.role)},
          {"can_write", RoleAllows(caller.role, Permission::kSetAlias)}};
}

absl::StatusOr<json> ConsoleApi::Gyros(const std::string& prefix, const std::string& page_token,
                                       int page_size) {
  if (page_size < 0 || page_size > 1000) {
    return absl::InvalidArgumentError("page_size must be 1..1000");
  }
  if (page_size == 0) page_size = kDefaultGyroPage;
  if (!prefix.empty()) {
    if (absl::Status s = ValidateSerial(prefix); !s.ok()) return s;
  }
  // A prefix search starts just below the prefix: ListGyros returns the
  // serials after the token's key (a serial). With P' the prefix whose last
  // byte is one less, P' followed by '~' (0x7E, the largest serial byte) up
  // to the 64-byte serial limit is the largest serial below every serial
  // starting with the prefix. A last byte '!' (the smallest) has no P': the
  // prefix without it is the key then.
  std::string token = page_token;
  if (token.empty() && !prefix.empty()) {
    std::string key = prefix;
    if (key.back() == '!') {
      key.pop_back();
    } else {
      key.back() = static_cast<char>(key.back() - 1);
      key.resize(kMaxSerialBytes, '~');
    }
    if (!key.empty()) token = registry_internal::EncodeGyroPageToken(key);
  }
  ModelRegistry& registry = engine_->models().registry();
  absl::StatusOr<Page<GyroInfo>> page =
      registry.ListGyros({.page_size = page_size, .page_token = token});
  if (!page.ok()) return page.status();
  json gyros = json::array();
  bool past_prefix = false;
  for (const GyroInfo& g : page->items) {
    if (!prefix.empty() && g.serial.compare(0, prefix.size(), prefix) != 0) {
      past_prefix = true;
      break;
    }
    json row = {{"serial", g.serial},
                {"num_versions", g.num_versions},
                {"latest_version", g.latest_version},
                {"created_at", TimeText(g.created_at)},
                {"latest", nullptr}};
    absl::StatusOr<std::vector<AliasInfo>> aliases = registry.ListAliases(g.serial);
    if (!aliases.ok()) return aliases.status();
    row["aliases"] = AliasesJson(*aliases);
    if (g.latest_version > 0) {
      absl::StatusOr<Page<ModelVersionInfo>> newest =
          registry.ListModels(g.serial, {.page_size = 1, .page_token = ""});
      if (!newest.ok()) return newest.status();
      if (!newest->items.empty()) row["latest"] = VersionJson(newest->items.front());
    }
    gyros.push_back(std::move(row));
  }
  return json{{"gyros", gyros},
              {"next_page_token", past_prefix ? std::string() : page->next_page_token}};
}

absl::StatusOr<json> ConsoleApi::Gyro(const std::string& serial) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  ModelRegistry& registry = engine_->models().registry();
  json versions = json::array();
  std::string token;
  do {
    absl::StatusOr<Page<ModelVersionInfo>> page =
        registry.ListModels(serial, {.page_size = 1000, .page_token = token});
    if (!page.ok()) return page.status();
    for (const ModelVersionInfo& m : page->items) versions.push_back(VersionJson(m));
    token = page->next_page_token;
  } while (!token.empty());
  absl::StatusOr<std::vector<AliasInfo>> aliases = registry.ListAliases(serial);
  if (!aliases.ok()) return aliases.status();
  absl::StatusOr<std::vector<AliasEvent>> history = registry.AliasHistory(serial, "");
  if (!history.ok()) return history.status();
  json events = json::array();
  for (const AliasEvent& e : *history) events.push_back(EventJson(e));
  return json{{"serial", serial},
              {"versions", versions},
              {"aliases", AliasesJson(*aliases)},
              {"history", events}};
}

absl::StatusOr<json> ConsoleApi::Model(const std::string& serial, std::int64_t version) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (version < 1) return absl::InvalidArgumentError("version must be at least 1");
  absl::StatusOr<std::shared_ptr<const StoredModel>> stored =
      engine_->models().StoredVersion(serial, version);
  if (!stored.ok()) return stored.status();
  absl::StatusOr<std::vector<AliasInfo>> aliases = engine_->models().ListAliases(serial);
  if (!aliases.ok()) return aliases.status();
  json at = json::array();
  for (const AliasInfo& a : *aliases) {
    if (a.version == version) at.push_back(a.alias);
  }
  const ModelVersionInfo& info = (*stored)->info;
  json report = json::parse(info.report_json, nullptr, false);
  if (report.is_discarded()) report = nullptr;
  absl::StatusOr<std::vector<ShadowComparison>> comparisons = engine_->shadows().List(serial);
  if (!comparisons.ok()) return comparisons.status();
  json compared = json::array();
  for (const ShadowComparison& c : *comparisons) {
    if (c.primary_version == version || c.shadow_version == version) {
      compared.push_back(ComparisonJson(c));
    }
  }
  json out = {
      {"info", VersionJson(info)}, {"aliases", at}, {"report", report}, {"comparisons", compared}};
  // A report whose traces do not parse still shows; the card says why it
  // has no plots.
  absl::StatusOr<json> figures = ValidationFiguresJson(report);
  out["validation_figures"] = figures.ok() ? *figures : json::array();
  if (!figures.ok()) out["validation_figures_error"] = std::string(figures.status().message());
  return out;
}

absl::StatusOr<json> ConsoleApi::SetAlias(const Caller& caller, const std::string& serial,
                                          const std::string& alias, std::int64_t version,
                                          std::optional<std::int64_t> expected_version) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = ValidateAlias(alias); !s.ok()) return s;
  absl::StatusOr<AliasEvent> event =
      engine_->models().SetAlias(serial, alias, version, expected_version, caller.name);
  if (!event.ok()) return event.status();
  return EventJson(*event);
}

absl::StatusOr<json> ConsoleApi::DeleteVersion(const Caller&, const std::string& serial,
                                               std::int64_t version) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = engine_->models().DeleteVersion(serial, version); !s.ok()) return s;
  return json{{"serial", serial}, {"deleted_version", version}};
}

absl::StatusOr<json> ConsoleApi::Evaluate(const std::string& serial, const std::string& selector,
                                          const json& files) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  absl::StatusOr<VersionSelection> selection = ParseSelector(selector);
  if (!selection.ok()) return selection.status();
  if (!files.is_array() || files.empty()) {
    return absl::InvalidArgumentError("records: give at least one {name, csv}");
  }
  const StreamLimits& limits = engine_->options().limits;
  std::vector<Record> records;
  std::int64_t samples = 0;
  for (const json& file : files) {
    if (!file.is_object() || !file.contains("csv") || !file["csv"].is_string()) {
      return absl::InvalidArgumentError("records: every entry needs a csv text");
    }
    const std::string name = file.value("name", std::string("upload.csv"));
    absl::StatusOr<std::vector<Record>> parsed = ParseCsv(file["csv"].get<std::string>(), name);
    if (!parsed.ok()) return parsed.status();
    for (Record& r : *parsed) {
      samples += static_cast<std::int64_t>(r.size());
      records.push_back(std::move(r));
    }
  }
  if (static_cast<std::int64_t>(records.size()) > limits.max_records ||
      samples > limits.max_samples) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "evaluate: ", records.size(), " records, ", samples, " samples; the limits are ",
        limits.max_records, " records and ", limits.max_samples, " samples per call"));
  }
  absl::StatusOr<ResolvedModel> resolved = engine_->models().LoadModel(serial, *selection);
  if (!resolved.ok()) return resolved.status();
  absl::StatusOr<double> hz_per_deg_per_h = engine_->models().ScaleFactorHzPerDegPerHour(serial);
  if (!hz_per_deg_per_h.ok()) return hz_per_deg_per_h.status();
  std::optional<ScaleFactor> scale;
  if (*hz_per_deg_per_h > 0.0) {
    absl::StatusOr<ScaleFactor> parsed = ScaleFactor::FromHzPerDegPerHour(*hz_per_deg_per_h);
    if (!parsed.ok()) return parsed.status();
    scale = *parsed;
  }
  std::vector<RecordTrace> traces;
  absl::StatusOr<Evaluation> evaluation = EvaluateModel(*resolved->model, records, {}, &traces);
  if (!evaluation.ok()) return evaluation.status();
  json out_records = json::array();
  for (std::size_t i = 0; i < evaluation->records.size(); ++i) {
    const RecordEvaluation& r = evaluation->records[i];
    const RecordTrace& t = traces[i];
    json row = RecordJson(r.name, r.score, scale);
    const std::string n = std::to_string(i);
    const AllanFigureOptions fits{.fit_before = &r.score.noise_before,
                                  .fit_after = &r.score.noise_after};
    row["figures"] = {{"bias", BiasFigureSvg("bias-" + n, "Bias: " + r.name, t.t_s, t.bias_hz,
                                             t.compensated_bias_hz)},
                      {"drift", DriftFigureSvg("drift-" + n, "Predicted drift: " + r.name, t.t_s,
                                               t.bias_hz, t.predicted_drift_hz)},
                      {"allan", AllanFigureSvg("allan-" + n, "Allan deviation: " + r.name,
                                               r.score.adev_before, r.score.adev_after, fits)}};
    out_records.push_back(std::move(row));
  }
  const OverallScore& o = evaluation->overall;
  const AllanFigureOptions fits{.fit_before = &o.noise_before, .fit_after = &o.noise_after};
  const json overall = OverallJson(o, scale);
  return json{{"serial", serial},
              {"version", resolved->version},
              {"resolved_from", resolved->resolved_from},
              {"scale_factor_hz_per_deg_per_h",
               scale.has_value() ? json(scale->hz_per_deg_per_h()) : json(nullptr)},
              {"records", out_records},
              {"overall", overall},
              {"overall_allan", AllanFigureSvg("allan-overall", "Allan deviation: all records",
                                               o.adev_before, o.adev_after, fits)}};
}

json ConsoleApi::Streams() const {
  json out = json::array();
  for (const OpenStreams::Info& s : streams_->List()) {
    out.push_back({{"id", s.id},
                   {"serial", s.serial},
                   {"version", s.version},
                   {"client", s.client},
                   {"opened_at", TimeText(s.opened_at)},
                   {"samples", s.samples},
                   {"samples_per_s", s.samples_per_s},
                   {"alarmed", s.alarmed}});
  }
  return json{{"streams", out}};
}

absl::StatusOr<json> ConsoleApi::LiveUpdate(std::int64_t id, double window_s) const {
  std::shared_ptr<const OpenStreams::Stream> stream = streams_->Find(id);
  if (stream == nullptr) {
    return absl::NotFoundError(absl::StrCat("no open Compensate stream ", id));
  }
  const OpenStreams::Info info = stream->info();
  const std::vector<OpenStreams::Bin> bins = stream->Bins();
  std::vector<double> t, raw, compensated;
  for (const OpenStreams::Bin& b : bins) {
    if (b.count == 0) continue;
    t.push_back(b.t_s);
    raw.push_back(b.raw_mean_hz);
    compensated.push_back(b.compensated_mean_hz);
  }
  std::size_t first = bins.size();
  while (first > 0 && !bins.empty() && bins[first - 1].t_s >= bins.back().t_s - window_s) --first;
  const RollingStd rolling = CombineBins(std::span<const OpenStreams::Bin>(bins).subspan(first));
  return json{
      {"id", info.id},
      {"serial", info.serial},
      {"version", info.version},
      {"client", info.client},
      {"samples", info.samples},
      {"samples_per_s", info.samples_per_s},
      {"window_s", window_s},
      {"window_samples", rolling.samples},
      {"rolling_std_raw_hz", rolling.raw_hz},
      {"rolling_std_compensated_hz", rolling.compensated_hz},
      {"window_flagged", rolling.flagged},
      // The mean 1-sigma of the window's answers; null without confidence.
      {"window_sigma_hz", rolling.sigma_count > 0 ? json(rolling.sigma_sum_hz /
                                                         static_cast<double>(rolling.sigma_count))
                                                  : json(nullptr)},
      {"alarmed", info.alarmed},
      {"stream_time_s", t.empty() ? 0.0 : t.back()},
      {"figure",
       BiasFigureSvg("live",
                     "Live: " + info.serial + " v" + std::to_string(info.version) + " (means of " +
                         std::to_string(static_cast<int>(OpenStreams::kBinS * 1000)) + " ms bins)",
                     t, raw, compensated)}};
}

}  // namespace gyrocomp
