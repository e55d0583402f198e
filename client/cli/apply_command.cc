#include <iostream>

#include "client/cli/exit_codes.h"
#include "client/cli/offline_verbs.h"
#include "core/data/csv.h"
#include "core/model/compensator.h"
#include "core/model/model_file.h"

namespace gyrocomp::cli {
namespace {

struct ApplyArgs {
  std::string model;
  std::string input;
  std::string out;
};

int RunApply(const ApplyArgs& a) {
  auto model = LoadModelFile(a.model);
  if (!model.ok()) return Fail(model.status());
  auto records = ReadCsvFile(a.input);
  if (!records.ok()) return Fail(records.status());
  if (records->size() != 1) {
    return Fail(absl::InvalidArgumentError(
        "'" + a.input + "' holds " + std::to_string(records->size()) +
        " records; apply writes one record per file"));
  }
  const Record& rec = records->front();
  const Compensation c = CompensateRecord(*model, rec);
  if (absl::Status s = WriteCsvFile(a.out, rec,
                                    {{"compensated_bias_hz", &c.compensated_bias_hz},
                                     {"predicted_drift_hz", &c.predicted_drift_hz}});
      !s.ok()) {
    return Fail(s);
  }
  std::cerr << "compensated " << rec.size() << " samples into " << a.out << '\n';
  return kExitOk;
}

}  // namespace

void AddApplyCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<ApplyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "apply", "compensate a CSV record with a model (adds compensated_bias_hz, predicted_drift_hz)");
  cmd->add_option("--model", args->model, "model file")->required();
  cmd->add_option("input", args->input, "input CSV")->required();
  cmd->add_option("--out", args->out, "output CSV")->required();
  cmd->callback([args, exit_code] { *exit_code = RunApply(*args); });
}

}  // namespace gyrocomp::cli
