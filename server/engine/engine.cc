#include "server/engine/engine.h"

#include <utility>

namespace gyrocomp {

Engine::Engine(std::unique_ptr<ModelRegistry> registry, const EngineOptions& options)
    : options_(options),
      models_(std::move(registry), options.model_cache_capacity, options.resolution_cache_capacity),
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
    const std::string& serial, const VersionSelection& selection, bool allow_period_mismatch) {
  absl::StatusOr<ResolvedModel> resolved = models_.LoadModel(serial, selection);
  if (!resolved.ok()) return resolved.status();
  return std::make_unique<CompensationSession>(
      serial, resolved->version, std::move(resolved->resolved_from), std::move(resolved->model),
      options_.limits, allow_period_mismatch);
}

}  // namespace gyrocomp
