#include "server/engine/training_job.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "core/live/evaluate.h"
#include "core/metrics/units.h"
#include "core/model/model_codec.h"
#include "core/train/record_split.h"
#include "core/train/report_json.h"
#include "core/train/sweep.h"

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
  s.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count();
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
      cancelled() ? absl::CancelledError("training cancelled before it started") : RunFitAndStore();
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
  TrainingOutcome outcome;
  Recipe recipe = recipe_;
  if (spec_.sweep) {
    if (absl::Status s = RunSweep(&recipe, &outcome, hooks); !s.ok()) return s;
  }
  absl::StatusOr<FitResult> fit = Fit(spec_.serial, records_, recipe, hooks);
  if (!fit.ok()) return fit.status();
  if (cancelled()) return absl::CancelledError("training cancelled; nothing was stored");

  SetPhase("store");
  NewModelVersion version;
  version.serial = spec_.serial;
  version.model_bytes = EncodeModel(fit->model);
  version.recipe = fit->report.recipe.empty() ? recipe_.name : fit->report.recipe;
  version.report_json = FitReportToJson(fit->report, outcome.sweep, outcome.sweep_picked);
  version.data_fingerprint = fit->report.data_fingerprint;
  version.station = spec_.station_id;
  version.notes = spec_.notes;
  version.parent_version = spec_.parent_version;
  if (!spec_.set_alias.empty()) version.set_alias = spec_.set_alias;
  absl::StatusOr<std::optional<ScaleFactor>> scale =
      ScaleFactorFromEitherForm(spec_.scale_factor_hz_per_deg_per_h, spec_.arcsec_per_pulse);
  if (!scale.ok()) return scale.status();
  if (scale->has_value()) version.set_scale_factor_hz_per_deg_per_h = (*scale)->hz_per_deg_per_h();
  version.actor = spec_.actor;
  absl::StatusOr<ModelVersionInfo> info = registry_->PutVersion(version);
  if (!info.ok()) return info.status();

  outcome.info = *std::move(info);
  // The figures of the training report's noise table: a scoring failure
  // does not undo a stored version.
  if (absl::StatusOr<Evaluation> scored = EvaluateModel(fit->model, records_); scored.ok()) {
    outcome.training_score = std::move(scored->overall);
  }
  if (absl::StatusOr<std::optional<double>> scale = registry_->GetScaleFactor(spec_.serial);
      scale.ok()) {
    outcome.scale_factor_hz_per_deg_per_h = scale->value_or(0.0);
  }
  outcome.report = std::move(fit->report);
  outcome.alias_set = spec_.set_alias;
  outcome.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count();
  return outcome;
}

absl::Status TrainingJob::RunSweep(Recipe* recipe, TrainingOutcome* outcome,
                                   const FitHooks& hooks) {
  SetPhase("sweep");
  const RecordSplit split = SplitRecords(records_, recipe->validation_fraction);
  if (split.held_out.empty()) {
    return absl::InvalidArgumentError(
        "the records are too short to hold out a test tail for the sweep (raise "
        "validation_fraction or send longer records)");
  }
  FitHooks sweep_hooks = hooks;
  sweep_hooks.on_progress = [this](const FitProgress& p) {
    std::lock_guard<std::mutex> lock(mu_);
    progress_ = p;
    phase_ = "sweep";
  };
  absl::StatusOr<SweepResult> sweep = Sweep(spec_.serial, split.train, split.held_out, *recipe,
                                            PaperSweepArchitectures(), sweep_hooks);
  if (!sweep.ok()) return sweep.status();
  outcome->sweep = sweep->rows;
  outcome->sweep_picked = sweep->picked;
  recipe->hidden = sweep->rows[static_cast<std::size_t>(sweep->picked)].hidden;
  return absl::OkStatus();
}

}  // namespace gyrocomp
