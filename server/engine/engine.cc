#include "server/engine/engine.h"

#include <utility>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "core/metrics/units.h"
#include "core/model/model_codec.h"
#include "server/engine/recipe_overrides.h"

namespace gyrocomp {
namespace {

absl::Status CheckPrintable(const std::string& value, absl::string_view field,
                            std::size_t max_bytes) {
  if (value.size() > max_bytes) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, " is ", value.size(), " bytes long; at most ", max_bytes, " allowed"));
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    const auto byte = static_cast<unsigned char>(value[i]);
    if (byte < 0x20 || byte == 0x7F) {
      return absl::InvalidArgumentError(absl::StrCat(field, " \"",
                                                     absl::CHexEscape(value.substr(0, 64)),
                                                     "\": byte ", i, " is a control character"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

Engine::Engine(std::unique_ptr<ModelRegistry> registry, const EngineOptions& options)
    : options_(options),
      registry_(std::move(registry)),
      cache_(registry_.get(), options.model_cache_capacity),
      resolutions_(&cache_, options.resolution_cache_capacity),
      pool_(std::make_unique<WorkerPool>(options.training_threads, options.training_queue)),
      evaluation_pool_(
          std::make_unique<WorkerPool>(options.evaluation_threads, options.evaluation_queue)) {
  // UNIMPLEMENTED (SQLite) leaves the resolution cache off: every stream
  // then resolves its selector in the registry.
  (void)registry_->Watch(&resolutions_);
}

Engine::~Engine() {
  Shutdown();
  evaluation_pool_.reset();  // joins the workers before the registry goes
  pool_.reset();
  registry_.reset();  // stops the change feed before the caches go
}

void Engine::Shutdown() {
  pool_->Shutdown();
  evaluation_pool_->Shutdown();
  std::lock_guard<std::mutex> lock(jobs_mu_);
  for (const std::weak_ptr<TrainingJob>& weak : jobs_) {
    if (std::shared_ptr<TrainingJob> job = weak.lock()) job->Cancel();
  }
}

absl::StatusOr<std::int64_t> Engine::ResolveVersion(const std::string& serial,
                                                    const VersionSelection& selection,
                                                    std::string* resolved_from) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  std::string selector;
  switch (selection.kind) {
    case VersionSelection::Kind::kVersion:
      if (selection.version < 1) {
        return absl::InvalidArgumentError(
            absl::StrCat("version ", selection.version, " is not a version number (1, 2, ...)"));
      }
      selector = absl::StrCat(selection.version);
      *resolved_from = absl::StrCat("version ", selection.version);
      break;
    case VersionSelection::Kind::kLatest:
      selector = "latest";
      *resolved_from = "latest";
      break;
    case VersionSelection::Kind::kAlias:
      if (absl::Status s = ValidateAlias(selection.alias); !s.ok()) return s;
      selector = selection.alias;
      *resolved_from = absl::StrCat("alias ", selection.alias);
      break;
  }
  const ResolutionCache::Lookup cached = resolutions_.Find(serial, selector);
  if (cached.version.has_value()) return *cached.version;
  absl::StatusOr<std::int64_t> version = registry_->Resolve(serial, selector);
  if (version.ok()) resolutions_.Insert(serial, selector, *version, cached.generation);
  return version;
}

absl::StatusOr<ResolvedModel> Engine::LoadModel(const std::string& serial,
                                                const VersionSelection& selection) {
  ResolvedModel out;
  absl::StatusOr<std::int64_t> version = ResolveVersion(serial, selection, &out.resolved_from);
  if (!version.ok()) return version.status();
  out.version = *version;
  absl::StatusOr<std::shared_ptr<const Model>> model = cache_.Get(serial, *version);
  if (!model.ok()) return model.status();
  out.model = *std::move(model);
  return out;
}

absl::StatusOr<std::unique_ptr<CompensationSession>> Engine::OpenCompensation(
    const std::string& serial, const VersionSelection& selection) {
  absl::StatusOr<ResolvedModel> resolved = LoadModel(serial, selection);
  if (!resolved.ok()) return resolved.status();
  return std::make_unique<CompensationSession>(serial, resolved->version,
                                               std::move(resolved->resolved_from),
                                               std::move(resolved->model), options_.limits);
}

absl::Status Engine::CheckTrainingSpec(const TrainingSpec& spec) {
  if (absl::Status s = ValidateSerial(spec.serial); !s.ok()) return s;
  if (!spec.set_alias.empty()) {
    if (absl::Status s = ValidateAlias(spec.set_alias); !s.ok()) return s;
  }
  if (absl::Status s = CheckPrintable(spec.station_id, "station_id", options_.max_station_bytes);
      !s.ok()) {
    return s;
  }
  if (spec.notes.size() > options_.max_notes_bytes) {
    return absl::InvalidArgumentError(absl::StrCat("notes are ", spec.notes.size(),
                                                   " bytes long; at most ",
                                                   options_.max_notes_bytes, " allowed"));
  }
  absl::StatusOr<Recipe> recipe = BuildRecipe(spec.recipe_name, spec.recipe_options);
  if (!recipe.ok()) return recipe.status();
  if (absl::Status s = ScaleFactorFromEitherForm(spec.scale_factor_hz_per_deg_per_h,
                                                 spec.arcsec_per_pulse)
                           .status();
      !s.ok()) {
    return s;
  }
  if (spec.parent_version.has_value()) {
    absl::StatusOr<StoredModel> parent =
        registry_->GetVersion(spec.serial, *spec.parent_version, false);
    if (!parent.ok()) return parent.status();
  }
  return absl::OkStatus();
}

absl::StatusOr<std::shared_ptr<TrainingJob>> Engine::StartTraining(TrainingSpec spec,
                                                                   std::vector<Record> records) {
  if (absl::Status s = CheckTrainingSpec(spec); !s.ok()) return s;
  absl::StatusOr<Recipe> recipe = BuildRecipe(spec.recipe_name, spec.recipe_options);
  if (!recipe.ok()) return recipe.status();
  auto job = std::make_shared<TrainingJob>(std::move(spec), *std::move(recipe), std::move(records),
                                           registry_.get());
  TrainingStats* stats = &training_stats_;
  absl::Status submitted = pool_->Submit([job, stats] {
    job->Run();
    stats->Record(job->outcome().status(), job->snapshot().elapsed_s);
  });
  if (absl::IsResourceExhausted(submitted)) {
    return absl::ResourceExhaustedError(absl::StrCat("training ", submitted.message(),
                                                     ": training-queue = ", options_.training_queue,
                                                     "; try again later"));
  }
  if (!submitted.ok()) return submitted;
  std::lock_guard<std::mutex> lock(jobs_mu_);
  jobs_.remove_if([](const std::weak_ptr<TrainingJob>& w) { return w.expired(); });
  jobs_.push_back(job);
  return job;
}

absl::StatusOr<Evaluation> Engine::Evaluate(const std::string& serial,
                                            const VersionSelection& selection,
                                            const std::vector<Record>& records) {
  absl::StatusOr<ResolvedModel> resolved = LoadModel(serial, selection);
  if (!resolved.ok()) return resolved.status();
  return EvaluateModel(*resolved->model, records);
}

absl::Status Engine::RunEvaluation(std::function<void()> work) {
  absl::Status s = evaluation_pool_->Submit(std::move(work));
  if (absl::IsResourceExhausted(s)) {
    return absl::ResourceExhaustedError(
        absl::StrCat("evaluation ", s.message(), ": evaluation queue = ", options_.evaluation_queue,
                     "; try again later"));
  }
  return s;
}

absl::StatusOr<ExportedModel> Engine::Export(const std::string& serial,
                                             const VersionSelection& selection) {
  std::string resolved_from;
  absl::StatusOr<std::int64_t> version = ResolveVersion(serial, selection, &resolved_from);
  if (!version.ok()) return version.status();
  absl::StatusOr<StoredModel> stored = registry_->GetVersion(serial, *version, true);
  if (!stored.ok()) return stored.status();
  ExportedModel out;
  out.serial = stored->info.serial;
  out.version = stored->info.version;
  out.recipe = stored->info.recipe;
  out.report_json = stored->info.report_json;
  out.data_fingerprint = stored->info.data_fingerprint;
  out.station = stored->info.station;
  out.notes = stored->info.notes;
  out.parent_version = stored->info.parent_version;
  out.created_at = stored->info.created_at;
  absl::StatusOr<std::optional<double>> scale = registry_->GetScaleFactor(serial);
  if (!scale.ok()) return scale.status();
  out.scale_factor_hz_per_deg_per_h = *scale;
  out.model_bytes = std::move(stored->model_bytes);
  return out;
}

absl::StatusOr<double> Engine::ScaleFactorHzPerDegPerHour(const std::string& serial) {
  absl::StatusOr<std::optional<double>> scale = registry_->GetScaleFactor(serial);
  if (!scale.ok()) return scale.status();
  return scale->value_or(0.0);
}

absl::StatusOr<Engine::Imported> Engine::Import(const std::string& serial, std::string_view file,
                                                const std::string& set_alias,
                                                const std::string& actor) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (!set_alias.empty()) {
    if (absl::Status s = ValidateAlias(set_alias); !s.ok()) return s;
  }
  absl::StatusOr<ExportedModel> exported = DecodeExportFile(file);
  if (!exported.ok()) return exported.status();
  if (exported->serial != serial) {
    return absl::InvalidArgumentError(absl::StrCat("the export file holds a model of serial \"",
                                                   absl::CHexEscape(exported->serial), "\", not \"",
                                                   absl::CHexEscape(serial), "\""));
  }
  absl::StatusOr<Model> model = DecodeModel(exported->model_bytes);
  if (!model.ok()) {
    return absl::DataLossError(
        absl::StrCat("the export file's model does not decode: ", model.status().message()));
  }
  if (model->serial != serial) {
    return absl::InvalidArgumentError(absl::StrCat("the export file's model belongs to serial \"",
                                                   absl::CHexEscape(model->serial), "\", not \"",
                                                   absl::CHexEscape(serial), "\""));
  }
  NewModelVersion version;
  version.serial = serial;
  version.model_bytes = std::move(exported->model_bytes);
  version.recipe = exported->recipe;
  version.report_json = exported->report_json;
  version.data_fingerprint = exported->data_fingerprint;
  version.station = exported->station;
  version.notes = exported->notes;
  version.set_scale_factor_hz_per_deg_per_h = exported->scale_factor_hz_per_deg_per_h;
  if (!set_alias.empty()) version.set_alias = set_alias;
  version.actor = actor;
  absl::StatusOr<ModelVersionInfo> info = registry_->PutVersion(version);
  if (!info.ok()) return info.status();
  return Imported{*std::move(info), exported->version};
}

absl::Status Engine::DeleteVersion(const std::string& serial, std::int64_t version) {
  if (absl::Status s = ValidateSerial(serial); !s.ok()) return s;
  if (absl::Status s = registry_->DeleteVersion(serial, version); !s.ok()) return s;
  cache_.Erase(serial, version);
  return absl::OkStatus();
}

}  // namespace gyrocomp
