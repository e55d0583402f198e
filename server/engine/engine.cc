#include "server/engine/engine.h"

#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"

namespace gyrocomp {
namespace {

// The shadow version for a stream on `primary`; errors as
// Engine::OpenCompensation says.
absl::StatusOr<ShadowModel> LoadShadow(ModelStore& models, const std::string& serial,
                                       const ResolvedModel& primary,
                                       const VersionSelection& selection) {
  absl::StatusOr<ResolvedModel> shadow = models.LoadModel(serial, selection);
  if (!shadow.ok()) {
    return absl::Status(shadow.status().code(),
                        absl::StrCat("shadow: ", shadow.status().message()));
  }
  if (shadow->version == primary.version) {
    return absl::InvalidArgumentError(absl::StrCat(
        "shadow ", shadow->resolved_from, " is version ", shadow->version, ", the stream's own (",
        primary.resolved_from, "); a shadow must be another version"));
  }
  const double primary_period_s = primary.model->sample_period_s;
  const double shadow_period_s = shadow->model->sample_period_s;
  if (std::abs(shadow_period_s - primary_period_s) > 1e-9 * primary_period_s) {
    return absl::FailedPreconditionError(absl::StrCat(
        "shadow ", shadow->resolved_from, " (version ", shadow->version, ") runs at ",
        shadow_period_s, " s per sample, the primary version ", primary.version, " at ",
        primary_period_s, " s; a shadow must share the primary's sample period"));
  }
  return ShadowModel{.version = shadow->version,
                     .resolved_from = std::move(shadow->resolved_from),
                     .model = std::move(shadow->model)};
}

}  // namespace

Engine::Engine(std::unique_ptr<ModelRegistry> registry, const EngineOptions& options)
    : options_(options),
      models_(std::move(registry), options.model_cache_capacity, options.resolution_cache_capacity),
      shadows_(&models_.registry(), options.shadow_write_interval),
      training_(&models_, {.threads = options.training_threads,
                           .queue = options.training_queue,
                           .max_notes_bytes = options.max_notes_bytes,
                           .max_station_bytes = options.max_station_bytes}),
      evaluations_(options.evaluation_threads, options.evaluation_queue),
      alarms_(&models_.registry()) {}

Engine::~Engine() { Shutdown(); }

void Engine::Shutdown() {
  training_.Shutdown();
  evaluations_.Shutdown();
}

absl::StatusOr<std::unique_ptr<CompensationSession>> Engine::OpenCompensation(
    const std::string& serial, const VersionSelection& selection, bool allow_period_mismatch,
    const std::optional<VersionSelection>& shadow) {
  absl::StatusOr<ResolvedModel> resolved = models_.LoadModel(serial, selection);
  if (!resolved.ok()) return resolved.status();
  std::optional<ShadowModel> shadow_model;
  if (shadow.has_value()) {
    absl::StatusOr<ShadowModel> s = LoadShadow(models_, serial, *resolved, *shadow);
    if (!s.ok()) return s.status();
    shadow_model = *std::move(s);
  }
  auto session = std::make_unique<CompensationSession>(
      serial, resolved->version, std::move(resolved->resolved_from), std::move(resolved->model),
      options_.limits, allow_period_mismatch);
  if (shadow_model.has_value()) {
    session->AttachShadow(*std::move(shadow_model), &shadows_, options_.shadow_flush_samples);
  }
  return session;
}

}  // namespace gyrocomp
