#include <iostream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "client/cli/exit_codes.h"
#include "client/cli/inputs.h"
#include "client/cli/offline_verbs.h"
#include "client/cli/progress.h"
#include "client/cli/table.h"
#include "core/train/sweep.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {
namespace {

struct SweepArgs {
  std::string serial = "SWEEP";
  std::string recipe = "paper";
  std::vector<std::string> options;
  std::vector<std::string> train;
  std::vector<std::string> test;
  bool json = false;
};

int RunSweep(const SweepArgs& a) {
  auto recipe = ResolveRecipe(a.recipe, a.options);
  if (!recipe.ok()) return Fail(recipe.status());
  auto train = ReadRecords(a.train);
  if (!train.ok()) return Fail(train.status());
  auto test = ReadRecords(a.test);
  if (!test.ok()) return Fail(test.status());
  ProgressLine progress;
  FitHooks hooks;
  hooks.on_progress = [&](const FitProgress& p) {
    progress.Update(
        absl::StrCat("sweep: ", p.phase, " member ", p.restart + 1, " epoch ", p.epoch));
  };
  auto sweep = Sweep(a.serial, *train, *test, *recipe, PaperSweepArchitectures(), hooks);
  if (!sweep.ok()) return Fail(sweep.status());
  if (a.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const SweepRow& r : sweep->rows) {
      rows.push_back({{"hidden", r.hidden},
                      {"train_rmse_hz", r.train_rmse_hz},
                      {"test_rmse_hz", r.test_rmse_hz},
                      {"heldout_ratio", r.heldout_ratio}});
    }
    std::cout << nlohmann::json{{"recipe", recipe->name},
                                {"rows", rows},
                                {"picked", sweep->rows[sweep->picked].hidden}}
                     .dump(2)
              << '\n';
    return kExitOk;
  }
  Table t({"hidden", "training error (Hz)", "testing error (Hz)", "held-out ratio", ""});
  for (std::size_t i = 0; i < sweep->rows.size(); ++i) {
    const SweepRow& r = sweep->rows[i];
    t.AddRow({absl::StrJoin(r.hidden, ","), Sci(r.train_rmse_hz, 4), Sci(r.test_rmse_hz, 4),
              Percent(r.heldout_ratio), static_cast<int>(i) == sweep->picked ? "<- picked" : ""});
  }
  t.Print(std::cout);
  return kExitOk;
}

}  // namespace

void AddSweepCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "architecture sweep in the layout of the paper's Table 1 (hidden 2..8, 2+3, 1+4)");
  cmd->add_option("train", args->train, "training CSV files")->required();
  cmd->add_option("--test", args->test, "testing CSV files")->required();
  cmd->add_option("--recipe", args->recipe, "recipe whose trainer is swept (default paper)");
  cmd->add_option("--set", args->options, "recipe override key=value (repeatable)");
  cmd->add_option("--serial", args->serial, "serial recorded in the models");
  cmd->add_flag("--json", args->json, "JSON output");
  cmd->callback([args, exit_code] { *exit_code = RunSweep(*args); });
}

}  // namespace gyrocomp::cli
