#include <iostream>

#include "client/cli/exit_codes.h"
#include "client/cli/mat_output.h"
#include "client/cli/offline_verbs.h"
#include "core/data/csv.h"
#include "core/live/live_score.h"
#include "core/live/record_cursor.h"
#include "core/model/model_file.h"
#include "matlab/model_mat.h"
#include "matlab/series_mat.h"

namespace gyrocomp::cli {
namespace {

struct ApplyArgs {
  std::string model;
  std::string input;
  std::string out;
  bool allow_period_mismatch = false;
  std::string format;  // csv | mat
};

// --format mat: the series, what the live path fed the model, and the model
// (docs/MATLAB.md).
absl::Status WriteApplyMat(const ApplyArgs& a, const Model& model, const Record& rec,
                           const LiveRun& run, const LiveDecisionLog& log,
                           const LiveOptions& options) {
  const LiveCounts& n = run.counts;
  matlab::MatValue counts =
      matlab::MatValue::Struct()
          .Set("glitch_samples", matlab::MatValue::Scalar(static_cast<double>(n.glitch_samples)))
          .Set("stuck_samples", matlab::MatValue::Scalar(static_cast<double>(n.stuck_samples)))
          .Set("gaps", matlab::MatValue::Scalar(static_cast<double>(n.gaps)))
          .Set("missing_samples", matlab::MatValue::Scalar(static_cast<double>(n.missing_samples)))
          .Set("gap_resets", matlab::MatValue::Scalar(static_cast<double>(n.gap_resets)));
  matlab::MatValue live = matlab::LiveLogToMat(log, options);
  live.Set("counts", std::move(counts));
  return WriteVerbMat(a.out, "apply",
                      matlab::MatValue::Struct()
                          .Set("series", matlab::LiveRunSeriesToMat(rec, run))
                          .Set("live", std::move(live))
                          .Set("model", matlab::ModelToMat(model)));
}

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
  LiveDecisionLog log;
  const LiveRun run = RunLive(model, rec, options, a.format == "mat" ? &log : nullptr);
  absl::Status written;
  if (a.format == "mat") {
    written = WriteApplyMat(a, model, rec, run, log, options);
  } else {
    const Compensation& c = run.compensation;
    const std::vector<double> flags(run.flags.begin(), run.flags.end());
    std::vector<CsvExtraColumn> columns = {{"compensated_bias_hz", &c.compensated_bias_hz},
                                           {"predicted_drift_hz", &c.predicted_drift_hz},
                                           {"live_flags", &flags}};
    // A model with confidence adds each answer's 1-sigma.
    if (!run.drift_sigma_hz.empty()) columns.push_back({"drift_sigma_hz", &run.drift_sigma_hz});
    written = WriteCsvFile(a.out, rec, columns);
  }
  if (!written.ok()) return Fail(written);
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
  cmd->add_option("--out", args->out, "output file")->required();
  AddFormatOption(cmd, &args->format, {"csv", "mat"},
                  "csv, or mat: a MATLAB file with the series, the model and what the live path "
                  "fed it (docs/MATLAB.md)");
  cmd->add_flag("--allow-period-mismatch", args->allow_period_mismatch,
                "compensate a record at another sample period than the model's");
  cmd->callback([args, exit_code] { *exit_code = RunApply(*args); });
}

}  // namespace gyrocomp::cli
