#include "server/engine/training_job.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "core/model/model_codec.h"
#include "server/engine/report_json.h"

namespace gyrocomp {

TrainingJob::TrainingJob(TrainingSpec spec, Recipe recipe, std::vector<Record> records,
                         ModelRegistry* registry)
    : spec_(std::move(spec)),
      recipe_(std::move(recipe)),
      records_(std::move(records)),
      registry_(registry),
      created_(std::chrono::steady_clock::now()) {}

void TrainingJob::Cancel() { cancelled_.store(true); }

void TrainingJob::SetPhase(const std::string& phase) {
  std::lock_guard<std::mutex> lock(mu_);
  phase_ = phase;
}

TrainingJob::Snapshot TrainingJob::snapshot() const {
  std::lock_guard<std::mutex> lock(mu_);
  Snapshot s;
  s.phase = phase_;
  s.progress = progress_;
  s.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count();
  s.done = done_;
  return s;
}

bool TrainingJob::done() const {
  std::lock_guard<std::mutex> lock(mu_);
  return done_;
}

const absl::StatusOr<TrainingOutcome>& TrainingJob::outcome() const {
  std::lock_guard<std::mutex> lock(mu_);
  return outcome_;
}

void TrainingJob::Run() {
  absl::StatusOr<TrainingOutcome> result =
      cancelled() ? absl::CancelledError("training cancelled before it started")
                  : RunFitAndStore();
  records_.clear();
  records_.shrink_to_fit();
  std::lock_guard<std::mutex> lock(mu_);
  outcome_ = std::move(result);
  done_ = true;
}

absl::StatusOr<TrainingOutcome> TrainingJob::RunFitAndStore() {
  SetPhase("preprocess");
  FitHooks hooks;
  hooks.on_progress = [this](const FitProgress& p) {
    std::lock_guard<std::mutex> lock(mu_);
    progress_ = p;
    if (!p.phase.empty()) phase_ = p.phase;
  };
  hooks.cancelled = [this] { return cancelled(); };
  absl::StatusOr<FitResult> fit = Fit(spec_.serial, records_, recipe_, hooks);
  if (!fit.ok()) return fit.status();
  if (cancelled()) return absl::CancelledError("training cancelled; nothing was stored");

  SetPhase("store");
  NewModelVersion version;
  version.serial = spec_.serial;
  version.model_bytes = EncodeModel(fit->model);
  version.recipe = fit->report.recipe.empty() ? recipe_.name : fit->report.recipe;
  version.report_json = FitReportToJson(fit->report);
  version.data_fingerprint = fit->report.data_fingerprint;
  version.station = spec_.station_id;
  version.notes = spec_.notes;
  version.parent_version = spec_.parent_version;
  if (!spec_.set_alias.empty()) version.set_alias = spec_.set_alias;
  version.actor = spec_.actor;
  absl::StatusOr<ModelVersionInfo> info = registry_->PutVersion(version);
  if (!info.ok()) return info.status();

  TrainingOutcome outcome;
  outcome.info = *std::move(info);
  outcome.report = std::move(fit->report);
  outcome.alias_set = spec_.set_alias;
  outcome.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count();
  return outcome;
}

}  // namespace gyrocomp
