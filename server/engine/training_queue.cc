#include "server/engine/training_queue.h"

#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/base/serial.h"
#include "core/metrics/units.h"
#include "core/train/recipe_options.h"

namespace gyrocomp {

TrainingQueue::TrainingQueue(ModelStore* store, const TrainingQueueOptions& options)
    : store_(store),
      options_(options),
      pool_(std::make_unique<WorkerPool>(options.threads, options.queue)) {}

TrainingQueue::~TrainingQueue() {
  Shutdown();
  pool_.reset();  // joins the workers
}

void TrainingQueue::Shutdown() {
  pool_->Shutdown();
  std::lock_guard<std::mutex> lock(jobs_mu_);
  for (const std::weak_ptr<TrainingJob>& weak : jobs_) {
    if (std::shared_ptr<TrainingJob> job = weak.lock()) job->Cancel();
  }
}

absl::StatusOr<Recipe> TrainingQueue::Admit(const TrainingSpec& spec) {
  if (absl::Status s = ValidateSerial(spec.serial); !s.ok()) return s;
  if (!spec.set_alias.empty()) {
    if (absl::Status s = ValidateAlias(spec.set_alias); !s.ok()) return s;
  }
  if (absl::Status s =
          CheckPrintableField(spec.station_id, "station_id", options_.max_station_bytes);
      !s.ok()) {
    return s;
  }
  if (spec.notes.size() > options_.max_notes_bytes) {
    return absl::InvalidArgumentError(absl::StrCat("notes are ", spec.notes.size(),
                                                   " bytes long; at most ",
                                                   options_.max_notes_bytes, " allowed"));
  }
  // Empty name: the default recipe. Options apply in key order.
  std::vector<std::pair<absl::string_view, absl::string_view>> options;
  for (const auto& [key, value] : spec.recipe_options) options.emplace_back(key, value);
  absl::StatusOr<Recipe> recipe =
      RecipeWithOptions(spec.recipe_name.empty() ? DefaultRecipeName() : spec.recipe_name, options);
  if (!recipe.ok()) return recipe.status();
  if (absl::Status s =
          ScaleFactorFromEitherForm(spec.scale_factor_hz_per_deg_per_h, spec.arcsec_per_pulse)
              .status();
      !s.ok()) {
    return s;
  }
  if (spec.parent_version.has_value()) {
    absl::StatusOr<StoredModel> parent =
        store_->GetVersion(spec.serial, *spec.parent_version, false);
    if (!parent.ok()) return parent.status();
  }
  return recipe;
}

absl::Status TrainingQueue::CheckSpec(const TrainingSpec& spec) { return Admit(spec).status(); }

absl::StatusOr<std::shared_ptr<TrainingJob>> TrainingQueue::Start(TrainingSpec spec,
                                                                  std::vector<Record> records) {
  absl::StatusOr<Recipe> recipe = Admit(spec);
  if (!recipe.ok()) return recipe.status();
  auto job = std::make_shared<TrainingJob>(std::move(spec), *std::move(recipe), std::move(records),
                                           &store_->registry());
  TrainingStats* stats = &stats_;
  absl::Status submitted = pool_->Submit([job, stats] {
    job->Run();
    stats->Record(job->outcome().status(), job->snapshot().elapsed_s);
  });
  if (absl::IsResourceExhausted(submitted)) {
    return absl::ResourceExhaustedError(absl::StrCat("training ", submitted.message(),
                                                     ": training-queue = ", options_.queue,
                                                     "; try again later"));
  }
  if (!submitted.ok()) return submitted;
  std::lock_guard<std::mutex> lock(jobs_mu_);
  jobs_.remove_if([](const std::weak_ptr<TrainingJob>& w) { return w.expired(); });
  jobs_.push_back(job);
  return job;
}

}  // namespace gyrocomp
