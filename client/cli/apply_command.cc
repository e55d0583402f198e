#include <iostream>

#include "client/cli/exit_codes.h"
#include "client/cli/offline_verbs.h"
#include "core/data/csv.h"
#include "core/live/live_score.h"
#include "core/live/record_cursor.h"
#include "core/model/model_file.h"

namespace gyrocomp::cli {
namespace {

struct ApplyArgs {
  std::string model;
  std::string input;
  std::string out;
  bool allow_period_mismatch = false;
};

int RunApply(const ApplyArgs& a) {
  auto file = LoadModelFile(a.model);
  if (!file.ok()) return Fail(file.status());
  const Model& model = file->model;
  auto records = ReadCsvFile(a.input);
  if (!records.ok()) return Fail(records.status());
  if (records->size() != 1) {
    return Fail(absl::InvalidArgumentError("'" + a.input + "' holds " +
                                           std::to_string(records->size()) +
                                           " records; apply writes one record per file"));
  }
  const Record& rec = records->front();
  // The Compensate stream's checks and live path, the record as one batch.
  PeriodCheck period;
  period.model_period_s = model.sample_period_s;
  period.allow_mismatch = a.allow_period_mismatch;
  period.model_label = "model " + model.serial;
  RecordCursor cursor(period);
  BatchView view;
  view.record_name = rec.name;
  view.t_s = rec.t_s;
  view.bias_hz = rec.bias_hz;
  view.intensity_v = rec.intensity_v;
  if (absl::Status s = cursor.Accept(view, nullptr); !s.ok()) return Fail(s);
  LiveOptions options;
  options.bridge_gaps = !a.allow_period_mismatch;
  const LiveRun run = RunLive(model, rec, options);
  const Compensation& c = run.compensation;
  const std::vector<double> flags(run.flags.begin(), run.flags.end());
  std::vector<CsvExtraColumn> columns = {{"compensated_bias_hz", &c.compensated_bias_hz},
                                         {"predicted_drift_hz", &c.predicted_drift_hz},
                                         {"live_flags", &flags}};
  // A model with confidence adds each answer's 1-sigma.
  if (!run.drift_sigma_hz.empty()) columns.push_back({"drift_sigma_hz", &run.drift_sigma_hz});
  if (absl::Status s = WriteCsvFile(a.out, rec, columns); !s.ok()) {
    return Fail(s);
  }
  std::cerr << "compensated " << rec.size() << " samples into " << a.out << " ("
            << run.counts.glitch_samples << " intensity glitch samples and "
            << run.counts.stuck_samples << " stuck samples bridged, " << run.counts.gaps
            << " gaps bridged, " << run.counts.gap_resets << " over the limit)\n";
  return kExitOk;
}

}  // namespace

void AddApplyCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<ApplyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "apply",
      "compensate a CSV record with a model as a live stream does (adds compensated_bias_hz, "
      "predicted_drift_hz, live_flags, and drift_sigma_hz for a model with confidence)");
  cmd->add_option("--model", args->model, "model file")->required();
  cmd->add_option("input", args->input, "input CSV")->required();
  cmd->add_option("--out", args->out, "output CSV")->required();
  cmd->add_flag("--allow-period-mismatch", args->allow_period_mismatch,
                "compensate a record at another sample period than the model's");
  cmd->callback([args, exit_code] { *exit_code = RunApply(*args); });
}

}  // namespace gyrocomp::cli
