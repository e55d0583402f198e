#include <iostream>

#include "client/cli/exit_codes.h"
#include "client/cli/inputs.h"
#include "client/cli/mat_output.h"
#include "client/cli/offline_verbs.h"
#include "client/cli/score_output.h"
#include "client/cli/units_flags.h"
#include "core/live/evaluate.h"
#include "core/model/model_file.h"

namespace gyrocomp::cli {
namespace {

struct ScoreArgs {
  std::string model;
  std::vector<std::string> inputs;
  bool json = false;
  bool offline_hampel = false;
  UnitsFlags units;
  std::string format;  // text | json | mat
  std::string out;     // --format mat
};

int RunScore(const ScoreArgs& a) {
  if (absl::Status s = CheckMatOut(a.format, a.out); !s.ok()) return Fail(s);
  absl::StatusOr<UnitsChoice> units = ResolveUnits(a.units, 0.0);
  if (!units.ok()) return Fail(units.status());
  auto file = LoadModelFile(a.model);
  if (!file.ok()) return Fail(file.status());
  const Model& model = file->model;
  auto records = ReadRecords(a.inputs);
  if (!records.ok()) return Fail(records.status());
  EvaluateOptions options;
  options.offline_hampel = a.offline_hampel;
  auto evaluation = EvaluateModel(model, *records, options);
  if (!evaluation.ok()) return Fail(evaluation.status());
  if (a.format == "mat") {
    // The --json document, as MATLAB structs (matlab/json_mat.h).
    absl::Status s =
        WriteJsonMat(a.out, "score", "evaluation", EvaluationJson(*evaluation, *units));
    if (!s.ok()) return Fail(s);
    std::cerr << "scores written to " << a.out << '\n';
  } else if (a.json || a.format == "json") {
    std::cout << EvaluationJson(*evaluation, *units).dump(2) << '\n';
  } else {
    PrintEvaluation(std::cout, *evaluation, *units);
  }
  return kExitOk;
}

}  // namespace

void AddScoreCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<ScoreArgs>();
  CLI::App* cmd = app.add_subcommand("score", "score a model on test records");
  cmd->add_option("--model", args->model, "model file")->required();
  cmd->add_option("inputs", args->inputs, "test CSV files")->required();
  cmd->add_flag("--json", args->json, "JSON output (--format json)");
  AddFormatOption(cmd, &args->format, {"text", "json", "mat"},
                  "text, json, or mat: the JSON's content as a MATLAB file --out names "
                  "(docs/MATLAB.md)");
  cmd->add_option("--out", args->out, "--format mat: the file to write");
  cmd->add_flag("--offline-hampel", args->offline_hampel,
                "offline only: the centred Hampel filter (15 samples of look-ahead) on the raw "
                "records first; not what a stream does");
  AddUnitsFlags(cmd, &args->units);
  cmd->callback([args, exit_code] { *exit_code = RunScore(*args); });
}

}  // namespace gyrocomp::cli
