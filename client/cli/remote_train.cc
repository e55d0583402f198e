// gyrocomp train: upload records to gyrocomp-server and train a new version.

#include <iostream>
#include <memory>

#include "absl/strings/str_join.h"
#include "client/cli/confidence_output.h"
#include "client/cli/exit_codes.h"
#include "client/cli/inputs.h"
#include "client/cli/noise_output.h"
#include "client/cli/remote_connection.h"
#include "client/cli/remote_interrupt.h"
#include "client/cli/remote_json.h"
#include "client/cli/remote_progress.h"
#include "client/cli/remote_verbs.h"
#include "client/cli/selection_output.h"
#include "client/cli/table.h"
#include "client/cli/units_flags.h"
#include "core/train/report_json.h"

namespace gyrocomp::cli {
namespace {

struct TrainArgs {
  RemoteFlags remote;
  std::string serial;
  std::string recipe;
  std::vector<std::string> options;
  std::string station;
  std::string notes;
  std::string alias;
  long long parent = 0;
  double scale_factor = 0.0;
  double arcsec_per_pulse = 0.0;
  UnitsFlags units;
  std::vector<std::string> inputs;
};

void PrintResult(const TrainResult& r, const UnitsChoice& units) {
  Table t({"serial", "version", "recipe", "architecture", "members", "epochs", "train_rmse_hz",
           "test_rmse_hz", "heldout_ratio", "records", "samples", "alias"});
  t.AddRow({r.serial, std::to_string(r.version), r.recipe, r.architecture,
            std::to_string(r.ensemble_size), std::to_string(r.epochs), Sci(r.train_rmse_hz),
            Sci(r.test_rmse_hz), Fixed(r.heldout_ratio, 4), std::to_string(r.num_records),
            std::to_string(r.num_samples), r.alias_set.empty() ? "-" : r.alias_set});
  t.Print(std::cout);
  if (!r.sweep.empty()) {
    std::cout << '\n';
    Table s({"hidden", "train_rmse_hz", "test_rmse_hz", "heldout_ratio"});
    for (const SweepRow& row : r.sweep) {
      s.AddRow({absl::StrJoin(row.hidden, ","), Sci(row.train_rmse_hz), Sci(row.test_rmse_hz),
                Fixed(row.heldout_ratio, 4)});
    }
    s.Print(std::cout);
  }
  if (!r.candidates.empty())
    std::cout << '\n' << SelectionText(r.candidates, r.selected, r.selection_reason);
  std::cout << ConfidenceLine(r.confidence_scale, r.confidence_coverage, r.confidence_samples);
  if (r.training_score.has_value()) {
    std::cout << '\n';
    PrintNoiseTable(std::cout,
                    "Noise coefficients, IEEE Std 952 (training records, "
                    "in-sample)",
                    SummarizeNoise(*r.training_score), units);
  }
}

int RunTrain(const TrainArgs& a) {
  TrainSpec spec;
  spec.serial = a.serial;
  spec.recipe = a.recipe;
  for (const std::string& kv : a.options) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      return Fail(absl::InvalidArgumentError("--set expects key=value, got '" + kv + "'"));
    }
    spec.recipe_options[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  spec.station_id = a.station;
  spec.notes = a.notes;
  spec.set_alias = a.alias;
  spec.parent_version = a.parent;
  spec.scale_factor_hz_per_deg_per_h = a.scale_factor;
  spec.arcsec_per_pulse = a.arcsec_per_pulse;

  absl::StatusOr<std::vector<Record>> records = ReadRecords(a.inputs);
  if (!records.ok()) return Fail(records.status());
  absl::StatusOr<std::unique_ptr<Client>> client = ConnectFromFlags(a.remote);
  if (!client.ok()) return FailConnect(client.status());

  InterruptScope interrupt;
  TrainProgressDisplay display;
  TrainCallbacks callbacks;
  callbacks.on_upload = [&](const UploadProgress& p) {
    display.Upload(p);
    return !InterruptScope::Interrupted();
  };
  callbacks.on_progress = [&](const TrainProgress& p) {
    display.Training(p);
    return !InterruptScope::Interrupted();
  };
  absl::StatusOr<TrainResult> result = (*client)->Train(spec, *records, callbacks);
  if (!result.ok()) return Fail(result.status());
  absl::StatusOr<UnitsChoice> units =
      ResolveUnits(a.units, result->training_score.has_value()
                                ? result->training_score->scale_factor_hz_per_deg_per_h
                                : 0.0);
  if (!units.ok()) {
    // The version is stored: report it in Hz rather than fail the call.
    std::cerr << "gyrocomp: warning: " << units.status().message() << "; showing Hz\n";
    units = UnitsChoice{};
  }
  if (a.remote.json) {
    nlohmann::json j = ToJson(*result);
    AddSelectionJson(j, result->candidates, result->selected, result->selection_reason);
    if (result->training_score.has_value()) {
      j["training_score"] = ToJson(*result->training_score, *units);
    }
    std::cout << j.dump(2) << '\n';
  } else {
    PrintResult(*result, *units);
  }
  return kExitOk;
}

}  // namespace

void AddTrainCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "train a new model version on gyrocomp-server");
  AddRemoteFlags(cmd, &args->remote);
  cmd->add_option("--serial", args->serial, "gyro serial number")->required();
  cmd->add_option("--recipe", args->recipe, "recipe preset (default: the server's)");
  cmd->add_option("--set", args->options, "recipe override key=value (repeatable)");
  cmd->add_option("--station", args->station, "id of this test station")
      ->envname("GYROCOMP_STATION");
  cmd->add_option("--notes", args->notes, "free-text notes stored with the version");
  cmd->add_option("--alias", args->alias, "alias to point at the new version, e.g. candidate");
  cmd->add_option("--parent", args->parent, "version this one derives from (lineage)");
  cmd->add_option("--scale-factor", args->scale_factor,
                  "the gyro's scale factor, Hz of beat frequency per deg/h, "
                  "stored with the version");
  cmd->add_option("--arcsec-per-pulse", args->arcsec_per_pulse,
                  "the same as arcsec per pulse (1 / Hz per deg/h)");
  AddUnitsOption(cmd, &args->units);
  cmd->add_option("inputs", args->inputs, "training CSV files")->required();
  cmd->callback([args, exit_code] { *exit_code = RunTrain(*args); });
}

}  // namespace gyrocomp::cli
