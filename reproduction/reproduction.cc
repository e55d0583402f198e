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
#include "sim/simulator.h"

namespace gyrocomp {
namespace {

constexpr sim::Scenario kScenarios[] = {sim::Scenario::kStartup, sim::Scenario::kModeHop,
                                        sim::Scenario::kCurrentStep};

absl::StatusOr<std::vector<Record>> Simulated(const std::string& serial, sim::Scenario scenario,
                                              std::uint64_t first_seed, int count) {
  std::vector<Record> out;
  for (int k = 0; k < count; ++k) {
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(k);
    GYRO_ASSIGN_OR_RETURN(sim::SimulatedRecord s, sim::Simulate(serial, scenario, seed));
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

}  // namespace

std::vector<PaperResult> PaperResults() {
  return {{sim::Scenario::kStartup, 0.0977, 0.0113, 0.116},
          {sim::Scenario::kModeHop, 0.0403, 0.0126, 0.313},
          {sim::Scenario::kCurrentStep, 0.2947, 0.0448, 0.152}};
}

// The best any intensity model could do on the simulator: subtract the
// simulator's own ground-truth drift from the deglitched record (what
// remains is the random walk and white noise intensity cannot explain).
absl::StatusOr<ReproductionRow> OracleRow(const ReproductionOptions& options,
                                          sim::Scenario scenario) {
  std::vector<RecordScore> scores;
  ReproductionRow row;
  row.recipe = "oracle";
  row.scenario = scenario;
  for (const std::string& serial : options.serials) {
    std::vector<RecordScore> serial_scores;
    for (int k = 0; k < options.test_records_per_scenario; ++k) {
      GYRO_ASSIGN_OR_RETURN(
          sim::SimulatedRecord s,
          sim::Simulate(serial, scenario, options.first_test_seed + static_cast<std::uint64_t>(k)));
      // Scored as the recipes' test records are (EvaluateModel: the raw
      // record, the causal scoring deglitch): a bias glitch is not drift.
      const Record& raw = s.record;
      std::vector<double> compensated(raw.size());
      for (std::size_t t = 0; t < compensated.size(); ++t) {
        compensated[t] = raw.bias_hz[t] - s.truth.drift_hz[t];
      }
      const ScoringSeries scored = DeglitchForScoring(raw.bias_hz, compensated);
      serial_scores.push_back(
          ScoreCompensation(raw.t_s, scored.bias_hz, scored.compensated_bias_hz, 0.0));
      scores.push_back(serial_scores.back());
    }
    row.serial_ratios.push_back(AggregateScores(serial_scores).ratio);
  }
  const OverallScore all = AggregateScores(scores);
  row.std_before_hz = all.std_before_hz;
  row.std_after_hz = all.std_after_hz;
  row.ratio = all.ratio;
  row.step_rmse_hz = all.step_rmse_hz;
  return row;
}

absl::StatusOr<ReproductionResult> RunReproduction(
    const ReproductionOptions& options, const std::function<void(const std::string&)>& on_status) {
  const auto start = std::chrono::steady_clock::now();
  ReproductionResult result;
  for (const std::string& recipe_name : options.recipes) {
    if (recipe_name == "oracle") {
      for (sim::Scenario s : kScenarios) {
        GYRO_ASSIGN_OR_RETURN(ReproductionRow row, OracleRow(options, s));
        result.rows.push_back(std::move(row));
      }
      continue;
    }
    GYRO_ASSIGN_OR_RETURN(Recipe recipe, RecipeFromSpec(recipe_name));
    Pool pools[3];
    std::vector<double> serial_ratios[3];
    for (const std::string& serial : options.serials) {
      std::vector<Record> train;
      std::vector<Record> tests[3];
      for (int s = 0; s < 3; ++s) {
        GYRO_ASSIGN_OR_RETURN(
            std::vector<Record> tr,
            Simulated(serial, kScenarios[s], 1, options.train_records_per_scenario));
        for (Record& r : tr) train.push_back(std::move(r));
        GYRO_ASSIGN_OR_RETURN(tests[s], Simulated(serial, kScenarios[s], options.first_test_seed,
                                                  options.test_records_per_scenario));
      }
      GYRO_ASSIGN_OR_RETURN(FitResult fit, Fit(serial, train, recipe));
      if (on_status) {
        on_status(absl::StrCat(recipe_name, " ", serial, ": validation ratio ",
                               fit.report.validation_ratio));
      }
      for (int s = 0; s < 3; ++s) {
        GYRO_ASSIGN_OR_RETURN(Evaluation eval, EvaluateModel(fit.model, tests[s]));
        pools[s].Add(eval.overall);
        serial_ratios[s].push_back(eval.overall.ratio);
      }
    }
    for (int s = 0; s < 3; ++s) {
      ReproductionRow row;
      row.recipe = recipe_name;
      row.scenario = kScenarios[s];
      row.std_before_hz = pools[s].stds.before();
      row.std_after_hz = pools[s].stds.after();
      row.ratio = pools[s].stds.Ratio();
      row.serial_ratios = serial_ratios[s];
      row.step_rmse_hz = pools[s].steps.Value();
      result.rows.push_back(std::move(row));
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace gyrocomp
