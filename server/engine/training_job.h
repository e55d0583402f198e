#ifndef GYROCOMP_SERVER_ENGINE_TRAINING_JOB_H_
#define GYROCOMP_SERVER_ENGINE_TRAINING_JOB_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/metrics/score.h"
#include "core/train/fit.h"
#include "core/train/recipe.h"
#include "registry/model_registry.h"

namespace gyrocomp {

// What a Train call asked for, already validated by TrainingQueue::Start.
struct TrainingSpec {
  std::string serial;
  std::string recipe_name;  // empty: default recipe
  std::map<std::string, std::string> recipe_options;
  std::string station_id;
  std::string notes;      // stored verbatim
  std::string set_alias;  // empty: none
  std::optional<std::int64_t> parent_version;
  std::string actor;   // token name, for history
  bool sweep = false;  // architecture sweep first (TrainSpec.sweep)
  // The gyro's scale factor to store with the version, in one of its two
  // forms (TrainSpec); 0 and 0 keep the gyro's as it is.
  double scale_factor_hz_per_deg_per_h = 0.0;
  double arcsec_per_pulse = 0.0;
};

// A successful training: the stored version and how it was trained.
struct TrainingOutcome {
  ModelVersionInfo info;
  FitReport report;
  std::string alias_set;  // empty when none
  double elapsed_s = 0.0;
  std::vector<SweepRow> sweep;  // empty unless a sweep ran
  int sweep_picked = 0;         // row whose architecture was stored
  // The stored model scored on every training record (EvaluateModel's
  // pooled score, noise coefficients included); unset if that failed.
  std::optional<OverallScore> training_score;
  // The gyro's scale factor after the store, Hz per deg/h; 0 when none.
  double scale_factor_hz_per_deg_per_h = 0.0;
};

// One training run: fit, encode, store. Run() executes it on a worker
// thread; the RPC layer polls snapshot() to stream progress and reads
// outcome() once done() is true.
//
// Nothing is written to the registry unless the fit succeeds and the job
// was not cancelled; the version and its alias are written in one registry
// transaction (ModelRegistry::PutVersion).
//
// Thread-safe.
class TrainingJob {
 public:
  TrainingJob(TrainingSpec spec, Recipe recipe, std::vector<Record> records,
              ModelRegistry* registry);

  // Runs the job to completion. Called once, from a worker thread.
  void Run();

  // Asks the job to stop: a queued job finishes CANCELLED without running,
  // a running fit stops at its next cancellation poll. Idempotent.
  void Cancel();
  bool cancelled() const { return cancelled_.load(); }

  struct Snapshot {
    std::string phase;       // "queued", then FitProgress phases, "store"
    FitProgress progress;    // the latest one the fit reported
    double elapsed_s = 0.0;  // since the job was created
    bool done = false;
  };
  Snapshot snapshot() const;
  bool done() const;

  // CANCELLED, the fit's error (INVALID_ARGUMENT for bad or too few
  // samples), the registry's error, or the outcome.
  // REQUIRES: done().
  const absl::StatusOr<TrainingOutcome>& outcome() const;

  const TrainingSpec& spec() const { return spec_; }

 private:
  absl::StatusOr<TrainingOutcome> RunFitAndStore();
  // The sweep (spec_.sweep): rows, picked row, and the recipe to store.
  absl::Status RunSweep(Recipe* recipe, TrainingOutcome* outcome, const FitHooks& hooks);
  void SetPhase(const std::string& phase);

  const TrainingSpec spec_;
  const Recipe recipe_;
  std::vector<Record> records_;  // released once the fit is done
  ModelRegistry* const registry_;
  const std::chrono::steady_clock::time_point created_;
  std::atomic<bool> cancelled_{false};

  mutable std::mutex mu_;
  std::string phase_ = "queued";
  FitProgress progress_;
  bool done_ = false;
  absl::StatusOr<TrainingOutcome> outcome_ = absl::UnknownError("not finished");
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_TRAINING_JOB_H_
