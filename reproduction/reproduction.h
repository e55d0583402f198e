#ifndef GYROCOMP_REPRODUCTION_REPRODUCTION_H_
#define GYROCOMP_REPRODUCTION_REPRODUCTION_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "sim/profile.h"
#include "sim/scenario.h"

namespace gyrocomp {

// The paper's experiment on simulated benches: for each serial, one model is
// trained on records of all three scenarios (SEED-METHOD step 7: a model
// must see every kind of event), then scored on fresh records of each
// scenario (other seeds, never seen in training). The hard profile adds an
// experiment whose start-up temperatures in training and test are disjoint
// (reproduction/experiments.h).
struct ReproductionOptions {
  // The bench (sim/profile.h). For kHard, use HardSerials()
  // (reproduction/experiments.h): 30 serials in the reported tables.
  sim::SimProfile profile = sim::SimProfile::kEasy;
  std::vector<std::string> serials = {"DILAG-1001", "DILAG-1002", "DILAG-1003"};
  // Seeds 1 .. n. Three mode-hop records hold 9 to 15 hops: with two, one
  // of the simulated serials never visits one of its neighbour modes in
  // training (SEED-METHOD: rare events dominate).
  int train_records_per_scenario = 3;
  int test_records_per_scenario = 2;  // seeds first_test_seed ..
  // 1001 for the reported tables; recipes are tuned on another range (501)
  // so that the reported records never steered a choice.
  std::uint64_t first_test_seed = 1001;
  // Recipe specs (RecipeFromSpec: "oe" or "oe:average_factor=10"); "oracle"
  // subtracts the simulator's ground-truth drift (the floor set by what
  // intensity cannot explain), "bound" the simulator's drift law applied to
  // the measured intensity (reproduction/truth_rows.h). The bound is
  // computed for the ratios to it whether listed or not.
  std::vector<std::string> recipes = {"oracle", "bound", "paper",    "linear",
                                      "lm",     "drift", "ensemble", "oe"};
};

// The paper's results (SEED-METHOD.md): std before, after, after/before.
struct PaperResult {
  sim::Scenario scenario;
  double std_before_hz;
  double std_after_hz;
  double ratio;
};
std::vector<PaperResult> PaperResults();

// One (recipe, experiment) cell, pooled over serials and test records.
struct ReproductionRow {
  std::string recipe;
  std::string experiment;  // Experiment::name: "startup", ..., "startup-disjoint"
  sim::Scenario scenario;
  double std_before_hz = 0.0;
  double std_after_hz = 0.0;
  double ratio = 0.0;                 // pooled over serials
  std::vector<double> serial_ratios;  // one per serial, in options order
  double step_rmse_hz = 0.0;
  double median_ratio = 0.0;  // median of serial_ratios
  // Per serial, this row's ratio over the bound's: their median and its
  // bootstrap 95 % interval over serials (reproduction/bootstrap.h).
  double to_bound = 0.0;
  double to_bound_lo = 0.0;
  double to_bound_hi = 0.0;
  double smoothing_s = -1.0;  // the bound row: its smoothing τ; -1 otherwise
};

struct ReproductionResult {
  std::vector<ReproductionRow> rows;  // recipes x experiments, options order
  double seconds = 0.0;               // wall time of the whole run
};

// Runs the experiment. on_status gets a line per fitted model.
absl::StatusOr<ReproductionResult> RunReproduction(
    const ReproductionOptions& options,
    const std::function<void(const std::string&)>& on_status = {});

}  // namespace gyrocomp

#endif  // GYROCOMP_REPRODUCTION_REPRODUCTION_H_
