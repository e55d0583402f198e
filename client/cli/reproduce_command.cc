#include <iostream>

#include "absl/strings/str_join.h"
#include "client/cli/exit_codes.h"
#include "client/cli/offline_verbs.h"
#include "client/cli/table.h"
#include "nlohmann/json.hpp"
#include "reproduction/experiments.h"
#include "reproduction/reproduction.h"

namespace gyrocomp::cli {
namespace {

struct ReproduceArgs {
  std::vector<std::string> recipes;
  std::vector<std::string> serials;
  int train_records = ReproductionOptions{}.train_records_per_scenario;
  int test_records = ReproductionOptions{}.test_records_per_scenario;
  std::uint64_t first_test_seed = ReproductionOptions{}.first_test_seed;
  std::string profile = "easy";
  int serial_count = 30;
  bool json = false;
};

const PaperResult* PaperFor(const std::vector<PaperResult>& paper, sim::Scenario s) {
  for (const PaperResult& p : paper) {
    if (p.scenario == s) return &p;
  }
  return nullptr;
}

int RunReproduce(const ReproduceArgs& a) {
  auto profile = sim::ParseSimProfile(a.profile);
  if (!profile.ok()) return Fail(profile.status());
  ReproductionOptions options;
  options.profile = *profile;
  if (*profile == sim::SimProfile::kHard) options.serials = HardSerials(a.serial_count);
  if (!a.recipes.empty()) options.recipes = a.recipes;
  if (!a.serials.empty()) options.serials = a.serials;
  options.train_records_per_scenario = a.train_records;
  options.test_records_per_scenario = a.test_records;
  options.first_test_seed = a.first_test_seed;
  auto result =
      RunReproduction(options, [](const std::string& line) { std::cerr << line << '\n'; });
  if (!result.ok()) return Fail(result.status());
  const std::vector<PaperResult> paper = PaperResults();
  if (a.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const ReproductionRow& r : result->rows) {
      rows.push_back({{"recipe", r.recipe},
                      {"experiment", r.experiment},
                      {"scenario", sim::ScenarioName(r.scenario)},
                      {"std_before_hz", r.std_before_hz},
                      {"std_after_hz", r.std_after_hz},
                      {"ratio", r.ratio},
                      {"serial_ratios", r.serial_ratios},
                      {"step_rmse_hz", r.step_rmse_hz},
                      {"median_ratio", r.median_ratio},
                      {"to_bound", r.to_bound},
                      {"to_bound_ci95", {r.to_bound_lo, r.to_bound_hi}},
                      {"bound_smoothing_s", r.smoothing_s},
                      {"paper_ratio", PaperFor(paper, r.scenario)->ratio}});
    }
    std::cout << nlohmann::json{{"profile", a.profile},
                                {"rows", rows},
                                {"seconds", result->seconds}}
                     .dump(2)
              << '\n';
    return kExitOk;
  }
  // Many serials (the hard bench's 30) would make the per-serial column
  // unreadable: the median and the ratio to the bound summarise them.
  const bool per_serial = options.serials.size() <= 6;
  std::vector<std::string> header = {"experiment", "recipe", "std_before_hz",  "std_after_hz",
                                     "ratio",      "median", "x bound [95 %]", "paper ratio"};
  if (per_serial) header.push_back("per serial");
  Table t(header);
  for (const ReproductionRow& r : result->rows) {
    std::vector<std::string> per;
    for (double x : r.serial_ratios) per.push_back(Percent(x));
    const PaperResult* p = PaperFor(paper, r.scenario);
    std::string recipe = r.recipe;
    if (r.smoothing_s >= 0.0) recipe += absl::StrCat(" (tau ", r.smoothing_s, " s)");
    std::vector<std::string> cells = {
        r.experiment,
        recipe,
        Sci(r.std_before_hz, 4),
        Sci(r.std_after_hz, 4),
        Percent(r.ratio),
        Percent(r.median_ratio),
        absl::StrCat(Fixed(r.to_bound, 2), " [", Fixed(r.to_bound_lo, 2), ", ",
                     Fixed(r.to_bound_hi, 2), "]"),
        Percent(p->ratio)};
    if (per_serial) cells.push_back(absl::StrJoin(per, " "));
    t.AddRow(cells);
  }
  t.Print(std::cout);
  std::cout << "(" << Fixed(result->seconds, 1) << " s)\n";
  return kExitOk;
}

}  // namespace

void AddReproduceCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand("reproduce",
                                     "the paper's experiments on simulated "
                                     "benches, beside the paper's numbers");
  cmd->add_option("--recipe", args->recipes, "recipes to compare (repeatable)");
  cmd->add_option("--serial", args->serials, "simulated serials (repeatable)");
  cmd->add_option("--profile", args->profile,
                  "easy | hard: which simulated bench (docs/SIMULATOR.md; default easy)");
  cmd->add_option("--serial-count", args->serial_count,
                  "hard profile without --serial: DILAG-2001 .. (2000 + N) (default 30)");
  cmd->add_option("--train-records", args->train_records,
                  "training records per scenario (default 3)");
  cmd->add_option("--test-records", args->test_records, "test records per scenario");
  cmd->add_option("--first-test-seed", args->first_test_seed,
                  "seed of the first test record (default 1001; tune on another range)");
  cmd->add_flag("--json", args->json, "JSON output");
  cmd->callback([args, exit_code] { *exit_code = RunReproduce(*args); });
}

}  // namespace gyrocomp::cli
