// gyrocomp compensate: compensate CSV records on gyrocomp-server, or follow
// a CSV a bench is still writing (--follow).

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "client/cli/exit_codes.h"
#include "client/cli/inputs.h"
#include "client/cli/mat_output.h"
#include "client/cli/remote_connection.h"
#include "client/cli/remote_csv_output.h"
#include "client/cli/remote_follow.h"
#include "client/cli/remote_interrupt.h"
#include "client/cli/remote_json.h"
#include "client/cli/remote_verbs.h"
#include "core/data/sample_channels.h"
#include "matlab/json_mat.h"
#include "matlab/series_mat.h"

namespace gyrocomp::cli {
namespace {

struct CompensateArgs {
  RemoteFlags remote;
  SelectorFlags selector;
  std::string serial;
  std::string input;
  std::string out;
  bool follow = false;
  double poll_s = 0.2;
  double idle_timeout_s = 0.0;  // 0: follow until interrupted
  int batch_samples = 8192;
  std::string shadow;  // selector text; empty: no shadow
  std::string format;  // csv | mat
};

struct Totals {
  std::int64_t records = 0;
  std::int64_t samples = 0;
};

// Where the answers go: CSV rows as they come, or (--format mat) the series
// written to a .mat file at the end.
struct AnswerSink {
  std::unique_ptr<CompensatedCsvWriter> csv;
  matlab::CompensatedSeries* series = nullptr;

  absl::Status Write(const SampleBatch& part, const CompensatedBatch& answer) {
    if (series != nullptr) {
      series->Append(part.record_index, part.record_name,
                     {.t_s = part.t_s,
                      .bias_hz = part.bias_hz,
                      .intensity_v = part.intensity_v,
                      .temperature_c = part.temperature_c,
                      .current_ma = part.current_ma,
                      .compensated_bias_hz = answer.compensated_bias_hz,
                      .predicted_drift_hz = answer.predicted_drift_hz,
                      .drift_sigma_hz = answer.drift_sigma_hz,
                      .live_flags = answer.flags});
      return absl::OkStatus();
    }
    csv->Write(part, answer);
    return csv->ok() ? absl::OkStatus() : absl::UnavailableError("cannot write the output");
  }
};

// Sends `batch` (at most batch_samples at a time) and writes the answers.
absl::Status Send(CompensateStream& stream, const SampleBatch& batch, int batch_samples,
                  AnswerSink& sink, Totals& totals) {
  Record r;
  r.name = batch.record_name;
  CopySampleChannels(batch, r);
  for (const SampleBatch& part : SplitRecord(r, batch.record_index, batch_samples)) {
    absl::StatusOr<CompensatedBatch> answer = stream.Process(part);
    if (!answer.ok()) return answer.status();
    if (absl::Status s = sink.Write(part, *answer); !s.ok()) return s;
    totals.samples += static_cast<std::int64_t>(part.size());
  }
  totals.records = std::max<std::int64_t>(totals.records, batch.record_index + 1);
  return absl::OkStatus();
}

absl::Status CompensateFile(const CompensateArgs& a, CompensateStream& stream, std::ostream& out,
                            matlab::CompensatedSeries* series, Totals& totals) {
  absl::StatusOr<std::vector<Record>> records = ReadRecords({a.input});
  if (!records.ok()) return records.status();
  CompensatedCsvWriter::Columns columns;
  columns.sigma = stream.info().has_confidence;
  columns.temperature = !records->front().temperature_c.empty();
  columns.current = !records->front().current_ma.empty();
  columns.record = records->size() > 1;
  AnswerSink sink;
  sink.series = series;
  if (series == nullptr) sink.csv = std::make_unique<CompensatedCsvWriter>(&out, columns);
  for (std::size_t k = 0; k < records->size(); ++k) {
    SampleBatch whole;
    const Record& r = (*records)[k];
    whole.record_index = static_cast<std::uint32_t>(k);
    whole.record_name = r.name;
    CopySampleChannels(r, whole);
    absl::Status s = Send(stream, whole, a.batch_samples, sink, totals);
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::Status FollowFile(const CompensateArgs& a, CompensateStream& stream, std::ostream& out,
                        matlab::CompensatedSeries* series, Totals& totals) {
  absl::StatusOr<std::unique_ptr<CsvFollower>> follower = CsvFollower::Open(a.input);
  if (!follower.ok()) return follower.status();
  InterruptScope interrupt;
  AnswerSink sink;
  sink.series = series;
  absl::Time last_data = absl::Now();
  while (!InterruptScope::Interrupted()) {
    absl::StatusOr<std::vector<SampleBatch>> batches = (*follower)->Poll();
    if (!batches.ok()) return batches.status();
    if (batches->empty()) {
      if (a.idle_timeout_s > 0.0 && absl::Now() - last_data > absl::Seconds(a.idle_timeout_s)) {
        break;
      }
      absl::SleepFor(absl::Seconds(a.poll_s));
      continue;
    }
    last_data = absl::Now();
    if (series == nullptr && sink.csv == nullptr) {
      CompensatedCsvWriter::Columns columns;
      columns.sigma = stream.info().has_confidence;
      columns.temperature = (*follower)->has_temperature();
      columns.current = (*follower)->has_current();
      columns.record = (*follower)->has_record_column();
      sink.csv = std::make_unique<CompensatedCsvWriter>(&out, columns);
    }
    for (const SampleBatch& batch : *batches) {
      absl::Status s = Send(stream, batch, a.batch_samples, sink, totals);
      if (!s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

int RunCompensate(const CompensateArgs& a) {
  if (a.remote.json && a.out.empty()) {
    return Fail(absl::InvalidArgumentError("--json prints a summary; give --out for the CSV"));
  }
  if (a.batch_samples < 1 || !(a.poll_s > 0.0) || a.idle_timeout_s < 0.0) {
    return Fail(
        absl::InvalidArgumentError("--batch-samples, --poll-s must be positive "
                                   "and --idle-timeout-s not negative"));
  }
  absl::StatusOr<ModelSelector> selector = SelectorFromFlags(a.selector);
  if (!selector.ok()) return Fail(selector.status());
  std::optional<ModelSelector> shadow;
  if (!a.shadow.empty()) {
    absl::StatusOr<ModelSelector> parsed = ParseModelSelector(a.shadow);
    if (!parsed.ok()) return Fail(parsed.status());
    shadow = *parsed;
  }
  absl::StatusOr<std::unique_ptr<Client>> client = ConnectFromFlags(a.remote);
  if (!client.ok()) return FailConnect(client.status());

  const bool mat = a.format == "mat";
  if (mat && a.out.empty()) return Fail(CheckMatOut(a.format, a.out));
  std::ofstream file;
  if (!a.out.empty() && !mat) {
    file.open(a.out, std::ios::binary | std::ios::trunc);
    if (!file) return Fail(absl::PermissionDeniedError("cannot create '" + a.out + "'"));
  }
  std::ostream& out = a.out.empty() ? std::cout : file;

  absl::StatusOr<std::unique_ptr<CompensateStream>> stream =
      (*client)->OpenCompensateStream(a.serial, *selector, shadow);
  if (!stream.ok()) return Fail(stream.status());
  if (!a.remote.json) {
    const CompensateStreamInfo& info = (*stream)->info();
    std::cerr << "gyrocomp: " << a.serial << " version " << info.version << " ("
              << info.resolved_from << ")";
    if (info.shadow_version != 0) {
      std::cerr << ", shadow version " << info.shadow_version << " (" << info.shadow_resolved_from
                << ")";
    }
    std::cerr << (a.follow ? ", following " : ", ") << a.input << '\n';
  }
  Totals totals;
  matlab::CompensatedSeries series;
  matlab::CompensatedSeries* to_series = mat ? &series : nullptr;
  absl::Status s = a.follow ? FollowFile(a, **stream, out, to_series, totals)
                            : CompensateFile(a, **stream, out, to_series, totals);
  const absl::Status finished = (*stream)->Finish();
  if (s.ok()) s = finished;
  if (s.ok() && mat) {
    s = WriteVerbMat(a.out, "compensate",
                     matlab::MatValue::Struct()
                         .Set("series", series.ToMat())
                         .Set("stream", matlab::JsonToMat(ToJson((*stream)->info()))));
  }
  if (!s.ok()) return Fail(s);
  if (a.remote.json) {
    nlohmann::json j = ToJson((*stream)->info());
    j["records"] = totals.records;
    j["samples"] = totals.samples;
    j["out"] = a.out;
    std::cout << j.dump(2) << '\n';
  } else if (!a.out.empty()) {
    std::cerr << "gyrocomp: compensated " << totals.samples << " samples in " << totals.records
              << (totals.records == 1 ? " record" : " records") << " into " << a.out << '\n';
  }
  return kExitOk;
}

}  // namespace

void AddCompensateCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<CompensateArgs>();
  CLI::App* cmd = app.add_subcommand("compensate",
                                     "compensate a CSV on gyrocomp-server (adds "
                                     "compensated_bias_hz, predicted_drift_hz, live_flags, and "
                                     "drift_sigma_hz for a model with confidence)");
  AddRemoteFlags(cmd, &args->remote);
  AddSelectorFlags(cmd, &args->selector);
  cmd->add_option("--serial", args->serial, "gyro serial number")->required();
  cmd->add_option("input", args->input, "input CSV")->required();
  cmd->add_option("--out", args->out, "output file (default: stdout; required for mat)");
  AddFormatOption(cmd, &args->format, {"csv", "mat"},
                  "csv, or mat: a MATLAB file with the series, written when the stream ends "
                  "(docs/MATLAB.md)");
  cmd->add_flag("--follow", args->follow,
                "keep reading rows the bench appends (like tail -f) until interrupted");
  cmd->add_option("--poll-s", args->poll_s, "--follow: seconds between looks at the file")
      ->capture_default_str();
  cmd->add_option("--idle-timeout-s", args->idle_timeout_s,
                  "--follow: stop after this many seconds without new rows (0: never)")
      ->capture_default_str();
  cmd->add_option("--batch-samples", args->batch_samples, "samples per message")
      ->capture_default_str();
  cmd->add_option("--shadow", args->shadow,
                  "also run this version on the server and record the comparison (`models "
                  "compare`); the answers stay the selected version's");
  cmd->callback([args, exit_code] { *exit_code = RunCompensate(*args); });
}

}  // namespace gyrocomp::cli
