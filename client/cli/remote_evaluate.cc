// gyrocomp evaluate: score a registry model on records, on the server.

#include <iostream>
#include <memory>

#include "client/cli/exit_codes.h"
#include "client/cli/inputs.h"
#include "client/cli/mat_output.h"
#include "client/cli/noise_output.h"
#include "client/cli/remote_connection.h"
#include "client/cli/remote_json.h"
#include "client/cli/remote_verbs.h"
#include "client/cli/score_table.h"
#include "client/cli/table.h"
#include "client/cli/units_flags.h"

namespace gyrocomp::cli {
namespace {

struct EvaluateArgs {
  RemoteFlags remote;
  SelectorFlags selector;
  std::string serial;
  std::vector<std::string> inputs;
  UnitsFlags units;
  std::string format;  // text | json | mat
  std::string out;     // --format mat
};

int RunEvaluate(const EvaluateArgs& a) {
  if (absl::Status s = CheckMatOut(a.format, a.out); !s.ok()) return Fail(s);
  absl::StatusOr<ModelSelector> selector = SelectorFromFlags(a.selector);
  if (!selector.ok()) return Fail(selector.status());
  absl::StatusOr<std::vector<Record>> records = ReadRecords(a.inputs);
  if (!records.ok()) return Fail(records.status());
  absl::StatusOr<std::unique_ptr<Client>> client = ConnectFromFlags(a.remote);
  if (!client.ok()) return FailConnect(client.status());
  absl::StatusOr<EvaluateResult> result = (*client)->Evaluate(a.serial, *selector, *records);
  if (!result.ok()) return Fail(result.status());
  absl::StatusOr<UnitsChoice> units =
      ResolveUnits(a.units, result->overall.scale_factor_hz_per_deg_per_h);
  if (!units.ok()) return Fail(units.status());
  if (a.format == "mat") {
    // The --json document, as MATLAB structs (matlab/json_mat.h).
    absl::Status s = WriteJsonMat(a.out, "evaluate", "evaluation", ToJson(*result, *units));
    if (!s.ok()) return Fail(s);
    if (!a.remote.json) std::cerr << "scores written to " << a.out << '\n';
    return kExitOk;
  }
  if (a.remote.json || a.format == "json") {
    std::cout << ToJson(*result, *units).dump(2) << '\n';
    return kExitOk;
  }
  std::cout << result->serial << " version " << result->version << '\n';
  Table t(ScoreHeader(*units));
  for (const EvaluatedRecord& r : result->records) {
    t.AddRow(ScoreRow(r.name, r, *units));
  }
  t.AddRow(ScoreRow(result->overall.name, result->overall, *units));
  t.Print(std::cout);
  std::cout << '\n';
  PrintNoiseTable(std::cout, "Noise coefficients, IEEE Std 952 (overall)",
                  SummarizeNoise(result->overall), *units);
  return kExitOk;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand("evaluate", "score a registry model on records (server-side)");
  AddRemoteFlags(cmd, &args->remote);
  AddSelectorFlags(cmd, &args->selector);
  cmd->add_option("--serial", args->serial, "gyro serial number")->required();
  cmd->add_option("inputs", args->inputs, "test CSV files")->required();
  AddUnitsFlags(cmd, &args->units);
  AddFormatOption(cmd, &args->format, {"text", "json", "mat"},
                  "text, json, or mat: the JSON's content as a MATLAB file --out names "
                  "(docs/MATLAB.md)");
  cmd->add_option("--out", args->out, "--format mat: the file to write");
  cmd->callback([args, exit_code] { *exit_code = RunEvaluate(*args); });
}

}  // namespace gyrocomp::cli
