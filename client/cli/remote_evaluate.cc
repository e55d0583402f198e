// gyrocomp evaluate: score a registry model on records, on the server.

#include <iostream>
#include <memory>

#include "client/cli/exit_codes.h"
#include "client/cli/inputs.h"
#include "client/cli/remote_connection.h"
#include "client/cli/remote_json.h"
#include "client/cli/remote_verbs.h"
#include "client/cli/table.h"

namespace gyrocomp::cli {
namespace {

struct EvaluateArgs {
  RemoteFlags remote;
  SelectorFlags selector;
  std::string serial;
  std::vector<std::string> inputs;
};

std::string OptionalSci(const std::optional<double>& v) {
  return v.has_value() ? Sci(*v) : "-";
}

void AddScoreRow(Table& t, const EvaluatedRecord& r) {
  t.AddRow({r.name, std::to_string(r.num_samples), Sci(r.std_before_hz),
            Sci(r.std_after_hz), Percent(r.ratio), Sci(r.step_rmse_hz),
            OptionalSci(r.stability_10s_before_hz),
            OptionalSci(r.stability_10s_after_hz),
            OptionalSci(r.stability_100s_before_hz),
            OptionalSci(r.stability_100s_after_hz)});
}

int RunEvaluate(const EvaluateArgs& a) {
  absl::StatusOr<ModelSelector> selector = SelectorFromFlags(a.selector);
  if (!selector.ok()) return Fail(selector.status());
  absl::StatusOr<std::vector<Record>> records = ReadRecords(a.inputs);
  if (!records.ok()) return Fail(records.status());
  absl::StatusOr<std::unique_ptr<Client>> client = ConnectFromFlags(a.remote);
  if (!client.ok()) return FailConnect(client.status());
  absl::StatusOr<EvaluateResult> result =
      (*client)->Evaluate(a.serial, *selector, *records);
  if (!result.ok()) return Fail(result.status());
  if (a.remote.json) {
    std::cout << ToJson(*result).dump(2) << '\n';
    return kExitOk;
  }
  std::cout << result->serial << " version " << result->version << '\n';
  Table t({"record", "samples", "std_before_hz", "std_after_hz", "after/before",
           "step_rmse_hz", "stab10_before", "stab10_after", "stab100_before",
           "stab100_after"});
  for (const EvaluatedRecord& r : result->records) AddScoreRow(t, r);
  AddScoreRow(t, result->overall);
  t.Print(std::cout);
  return kExitOk;
}

}  // namespace

void AddEvaluateCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "score a registry model on records (server-side)");
  AddRemoteFlags(cmd, &args->remote);
  AddSelectorFlags(cmd, &args->selector);
  cmd->add_option("--serial", args->serial, "gyro serial number")->required();
  cmd->add_option("inputs", args->inputs, "test CSV files")->required();
  cmd->callback([args, exit_code] { *exit_code = RunEvaluate(*args); });
}

}  // namespace gyrocomp::cli
