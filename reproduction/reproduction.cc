#include "reproduction/reproduction.h"

#include <chrono>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/base/status_macros.h"
#include "core/live/evaluate.h"
#include "core/live/live_score.h"
#include "core/metrics/pooled.h"
#include "core/train/fit.h"
#include "core/train/recipe.h"
#include "core/train/recipe_options.h"
#include "reproduction/bootstrap.h"
#include "reproduction/experiments.h"
#include "reproduction/truth_rows.h"
#include "sim/simulator.h"

namespace gyrocomp {
namespace {

// Every model is trained on records of all three (SEED-METHOD step 7).
constexpr sim::Scenario kTrainingScenarios[] = {sim::Scenario::kStartup, sim::Scenario::kModeHop,
                                                sim::Scenario::kCurrentStep};

absl::StatusOr<std::vector<Record>> Simulated(const std::string& serial, sim::Scenario scenario,
                                              std::uint64_t first_seed, int count,
                                              const std::function<sim::SimOptions(int)>& options) {
  std::vector<Record> out;
  for (int k = 0; k < count; ++k) {
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(k);
    GYRO_ASSIGN_OR_RETURN(sim::SimulatedRecord s,
                          sim::Simulate(serial, scenario, seed, options(k)));
    s.record.name =
        absl::StrCat(serial, "/", std::string(sim::ScenarioName(scenario)), "/seed", seed);
    out.push_back(std::move(s.record));
  }
  return out;
}

// Pools scenario figures over serials (pooled.h, as AggregateScores pools
// records).
struct Pool {
  PooledRatio stds;
  PooledRms steps;
  void Add(const OverallScore& s) {
    stds.Add(s.std_before_hz, s.std_after_hz, static_cast<double>(s.num_samples - s.num_records));
    steps.AddRms(s.step_rmse_hz, s.num_steps);
  }
};

// One recipe over every serial and experiment: a model per serial and
// training set, scored on the live path (EvaluateModel) on raw records.
absl::StatusOr<std::vector<ReproductionRow>> RecipeRows(
    const ReproductionOptions& options, const std::string& recipe_name,
    const std::function<void(const std::string&)>& on_status) {
  GYRO_ASSIGN_OR_RETURN(Recipe recipe, RecipeFromSpec(recipe_name));
  const std::vector<Experiment> experiments = Experiments(options.profile);
  std::vector<Pool> pools(experiments.size());
  std::vector<std::vector<double>> serial_ratios(experiments.size());
  for (const std::string& serial : options.serials) {
    for (int set = 0; set < TrainingSets(options.profile); ++set) {
      std::vector<Record> train;
      for (const sim::Scenario scenario : kTrainingScenarios) {
        GYRO_ASSIGN_OR_RETURN(
            std::vector<Record> tr,
            Simulated(serial, scenario, 1, options.train_records_per_scenario,
                      [&](int) { return TrainingOptions(options.profile, scenario, set); }));
        for (Record& r : tr) train.push_back(std::move(r));
      }
      GYRO_ASSIGN_OR_RETURN(FitResult fit, Fit(serial, train, recipe));
      if (on_status) {
        on_status(absl::StrCat(recipe_name, " ", serial, " (training set ", set,
                               "): validation ratio ", fit.report.validation_ratio));
      }
      for (std::size_t x = 0; x < experiments.size(); ++x) {
        const Experiment& e = experiments[x];
        if (e.training_set != set) continue;
        GYRO_ASSIGN_OR_RETURN(std::vector<Record> tests,
                              Simulated(serial, e.scenario, options.first_test_seed,
                                        options.test_records_per_scenario,
                                        [&](int k) { return TestOptions(options.profile, e, k); }));
        GYRO_ASSIGN_OR_RETURN(Evaluation eval, EvaluateModel(fit.model, tests));
        pools[x].Add(eval.overall);
        serial_ratios[x].push_back(eval.overall.ratio);
      }
    }
  }
  std::vector<ReproductionRow> rows;
  for (std::size_t x = 0; x < experiments.size(); ++x) {
    ReproductionRow row;
    row.recipe = recipe_name;
    row.experiment = experiments[x].name;
    row.scenario = experiments[x].scenario;
    row.std_before_hz = pools[x].stds.before();
    row.std_after_hz = pools[x].stds.after();
    row.ratio = pools[x].stds.Ratio();
    row.serial_ratios = serial_ratios[x];
    row.step_rmse_hz = pools[x].steps.Value();
    rows.push_back(std::move(row));
  }
  return rows;
}

// Fills median_ratio and the ratios to the bound of the same experiment.
void AddBoundRatios(const std::vector<ReproductionRow>& bounds, ReproductionRow& row) {
  if (!row.serial_ratios.empty()) row.median_ratio = Median(row.serial_ratios);
  for (const ReproductionRow& b : bounds) {
    if (b.experiment != row.experiment || b.serial_ratios.size() != row.serial_ratios.size()) {
      continue;
    }
    std::vector<double> to_bound;
    for (std::size_t s = 0; s < b.serial_ratios.size(); ++s) {
      to_bound.push_back(row.serial_ratios[s] / b.serial_ratios[s]);
    }
    const MedianInterval m = BootstrapMedian(to_bound);
    row.to_bound = m.median;
    row.to_bound_lo = m.lo;
    row.to_bound_hi = m.hi;
  }
}

}  // namespace

std::vector<PaperResult> PaperResults() {
  return {{sim::Scenario::kStartup, 0.0977, 0.0113, 0.116},
          {sim::Scenario::kModeHop, 0.0403, 0.0126, 0.313},
          {sim::Scenario::kCurrentStep, 0.2947, 0.0448, 0.152}};
}

absl::StatusOr<ReproductionResult> RunReproduction(
    const ReproductionOptions& options, const std::function<void(const std::string&)>& on_status) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<ReproductionRow> oracles;
  std::vector<ReproductionRow> bounds;
  for (const Experiment& e : Experiments(options.profile)) {
    GYRO_ASSIGN_OR_RETURN(TruthRows truth, ComputeTruthRows(options, e));
    oracles.push_back(std::move(truth.oracle));
    bounds.push_back(std::move(truth.bound));
  }
  ReproductionResult result;
  for (const std::string& recipe_name : options.recipes) {
    if (recipe_name == "oracle" || recipe_name == "bound") {
      const std::vector<ReproductionRow>& rows = recipe_name == "oracle" ? oracles : bounds;
      result.rows.insert(result.rows.end(), rows.begin(), rows.end());
      continue;
    }
    GYRO_ASSIGN_OR_RETURN(std::vector<ReproductionRow> rows,
                          RecipeRows(options, recipe_name, on_status));
    for (ReproductionRow& row : rows) result.rows.push_back(std::move(row));
  }
  for (ReproductionRow& row : result.rows) AddBoundRatios(bounds, row);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace gyrocomp
