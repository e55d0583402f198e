#include <iostream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "client/cli/confidence_output.h"
#include "client/cli/exit_codes.h"
#include "client/cli/inputs.h"
#include "client/cli/offline_verbs.h"
#include "client/cli/progress.h"
#include "client/cli/selection_output.h"
#include "client/cli/table.h"
#include "core/model/model_file.h"
#include "core/train/fit.h"
#include "core/train/report_json.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {
namespace {

struct FitArgs {
  std::string serial;
  std::string recipe;
  std::vector<std::string> options;
  std::string out;
  std::vector<std::string> inputs;
  bool json = false;
};

int RunFit(const FitArgs& a) {
  auto recipe = ResolveRecipe(a.recipe, a.options);
  if (!recipe.ok()) return Fail(recipe.status());
  auto records = ReadRecords(a.inputs);
  if (!records.ok()) return Fail(records.status());
  ProgressLine progress;
  FitHooks hooks;
  hooks.on_progress = [&](const FitProgress& p) {
    progress.Update(absl::StrCat(p.phase, " member ", p.restart + 1, " epoch ", p.epoch, " train ",
                                 Sci(p.train_rmse_hz), " Hz  val ", Sci(p.validation_rmse_hz),
                                 " Hz"));
  };
  auto fit = Fit(a.serial, *records, *recipe, hooks);
  if (!fit.ok()) return Fail(fit.status());
  const FitReport& r = fit->report;
  const std::string report_json = FitReportToJson(r);
  if (absl::Status s = SaveModelFile(
          a.out, OfflineModelFile(fit->model, report_json, r.data_fingerprint, absl::Now()));
      !s.ok()) {
    return Fail(s);
  }
  if (a.json) {
    nlohmann::json j = nlohmann::json::parse(report_json);
    j["serial"] = a.serial;
    j["model"] = a.out;
    std::cout << j.dump(2) << '\n';
    return kExitOk;
  }
  Table t({"serial", "recipe", "architecture", "members", "epochs", "train_rmse_hz",
           "validation_rmse_hz", "validation_ratio"});
  t.AddRow({a.serial, r.recipe, absl::StrJoin(r.layer_sizes, "x"), std::to_string(r.ensemble_size),
            std::to_string(r.epochs), Sci(r.train_rmse_hz, 4), Sci(r.validation_rmse_hz, 4),
            Percent(r.validation_ratio)});
  t.Print(std::cout);
  std::cout << "model written to " << a.out << " (" << r.num_records << " records, "
            << r.num_samples << " samples, " << r.glitches_replaced << " glitches replaced";
  if (r.hops_found > 0) {
    std::cout << ", " << r.hops_found << " mode hops into " << r.modes_tracked << " other modes";
  }
  std::cout << ")\n";
  std::cout << ConfidenceLine(r.confidence_scale, r.confidence_coverage, r.confidence_samples);
  std::cout << SelectionText(r.candidates, r.selected, r.selection_reason);
  return kExitOk;
}

}  // namespace

void AddFitCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<FitArgs>();
  CLI::App* cmd = app.add_subcommand("fit", "train a model offline from CSV records");
  cmd->add_option("--serial", args->serial, "gyro serial number")->required();
  cmd->add_option("--recipe", args->recipe, "recipe preset (default: " + DefaultRecipeName() + ")");
  cmd->add_option("--set", args->options, "recipe override key=value (repeatable)");
  cmd->add_option("--out", args->out, "model file to write (the portable .gyroexp format)")
      ->required();
  cmd->add_option("inputs", args->inputs, "training CSV files (each one record)")->required();
  cmd->add_flag("--json", args->json, "print the report as JSON");
  cmd->callback([args, exit_code] { *exit_code = RunFit(*args); });
}

}  // namespace gyrocomp::cli
