// gyrocomp models list|show|promote|history|export|import|delete and
// gyrocomp gyros list: the Registry service from the command line.

#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "client/cli/exit_codes.h"
#include "client/cli/mat_output.h"
#include "client/cli/remote_connection.h"
#include "client/cli/remote_json.h"
#include "client/cli/remote_verbs.h"
#include "client/cli/table.h"
#include "core/base/file_io.h"
#include "core/model/model_file.h"

namespace gyrocomp::cli {
namespace {

struct ModelsArgs {
  RemoteFlags remote;
  SelectorFlags selector;
  std::string serial;
  long long version = 0;
  std::string alias;
  long long expect = -1;  // -1: no compare-and-set
  std::string file;
  std::string out;
  std::vector<std::string> import_args;  // [serial] file
  std::string format;                    // models export: gyroexp | mat
};

std::string VersionText(std::int64_t v) { return v == 0 ? "-" : std::to_string(v); }

// Registers `name` under `group` with the remote flags; `run` gets a
// connected client.
CLI::App* AddVerb(CLI::App* group, const std::string& name, const std::string& help,
                  std::shared_ptr<ModelsArgs> args, int* exit_code,
                  int (*run)(Client&, const ModelsArgs&)) {
  CLI::App* cmd = group->add_subcommand(name, help);
  AddRemoteFlags(cmd, &args->remote);
  cmd->callback([args, exit_code, run] {
    absl::StatusOr<std::unique_ptr<Client>> client = ConnectFromFlags(args->remote);
    *exit_code = client.ok() ? run(**client, *args) : FailConnect(client.status());
  });
  return cmd;
}

void AddSerial(CLI::App* cmd, ModelsArgs* args) {
  cmd->add_option("serial,--serial", args->serial, "gyro serial number")->required();
}

// version -> aliases pointing at it.
std::map<std::int64_t, std::vector<std::string>> AliasesByVersion(
    const std::vector<AliasBinding>& aliases) {
  std::map<std::int64_t, std::vector<std::string>> out;
  for (const AliasBinding& a : aliases) out[a.version].push_back(a.alias);
  return out;
}

int RunList(Client& client, const ModelsArgs& a) {
  absl::StatusOr<std::vector<ModelInfo>> models = client.ListAllModels(a.serial);
  if (!models.ok()) return Fail(models.status());
  absl::StatusOr<std::vector<AliasBinding>> aliases = client.ListAliases(a.serial);
  if (!aliases.ok()) return Fail(aliases.status());
  auto by_version = AliasesByVersion(*aliases);
  if (a.remote.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const ModelInfo& m : *models) {
      nlohmann::json j = ToJson(m);
      j["aliases"] = by_version[m.version];
      list.push_back(j);
    }
    std::cout << nlohmann::json{{"serial", a.serial}, {"models", list}}.dump(2) << '\n';
    return kExitOk;
  }
  Table t({"version", "created_at", "recipe", "station", "parent", "bytes", "aliases"});
  for (const ModelInfo& m : *models) {
    t.AddRow({std::to_string(m.version), TimeText(m.created_at), m.recipe,
              m.station.empty() ? "-" : m.station, VersionText(m.parent_version),
              std::to_string(m.model_size_bytes), absl::StrJoin(by_version[m.version], ",")});
  }
  t.Print(std::cout);
  return kExitOk;
}

int RunShow(Client& client, const ModelsArgs& a) {
  absl::StatusOr<ModelSelector> selector = SelectorFromFlags(a.selector);
  if (!selector.ok()) return Fail(selector.status());
  absl::StatusOr<ModelDetails> d = client.GetModel(a.serial, *selector);
  if (!d.ok()) return Fail(d.status());
  const nlohmann::json report = nlohmann::json::parse(d->info.report_json, nullptr, false);
  if (a.remote.json) {
    nlohmann::json j = ToJson(d->info);
    j["aliases"] = d->aliases;
    j["report"] = report.is_discarded() ? nlohmann::json(d->info.report_json) : report;
    std::cout << j.dump(2) << '\n';
    return kExitOk;
  }
  const ModelInfo& m = d->info;
  Table t({"field", "value"});
  t.AddRow({"serial", m.serial});
  t.AddRow({"version", std::to_string(m.version)});
  t.AddRow({"aliases", d->aliases.empty() ? "-" : absl::StrJoin(d->aliases, ",")});
  t.AddRow({"created_at", TimeText(m.created_at)});
  t.AddRow({"recipe", m.recipe});
  t.AddRow({"station", m.station.empty() ? "-" : m.station});
  t.AddRow({"parent_version", VersionText(m.parent_version)});
  t.AddRow({"data_fingerprint", m.data_fingerprint});
  t.AddRow({"model_size_bytes", std::to_string(m.model_size_bytes)});
  t.AddRow({"notes", m.notes.empty() ? "-" : m.notes});
  t.Print(std::cout);
  if (!m.report_json.empty()) {
    // The validation traces are for plots (the console, --json): a count
    // here, not thousands of lines of numbers.
    nlohmann::json shown = report;
    if (shown.is_object() && shown.contains("validation_traces")) {
      shown["validation_traces"] =
          absl::StrCat(shown["validation_traces"].size(), " records (see --json or the console)");
    }
    std::cout << "\nreport:\n" << (report.is_discarded() ? m.report_json : shown.dump(2)) << '\n';
  }
  return kExitOk;
}

int RunPromote(Client& client, const ModelsArgs& a) {
  std::optional<std::int64_t> expected;
  if (a.expect >= 0) expected = a.expect;
  absl::StatusOr<AliasMove> move = client.SetAlias(a.serial, a.alias, a.version, expected);
  if (!move.ok()) return Fail(move.status());
  if (a.remote.json) {
    std::cout << ToJson(*move).dump(2) << '\n';
  } else {
    std::cout << move->serial << ' ' << move->alias << ": " << VersionText(move->from_version)
              << " -> " << VersionText(move->to_version) << " (by " << move->actor << ")\n";
  }
  return kExitOk;
}

int RunHistory(Client& client, const ModelsArgs& a) {
  absl::StatusOr<std::vector<AliasMove>> moves = client.AliasHistory(a.serial, a.alias);
  if (!moves.ok()) return Fail(moves.status());
  if (a.remote.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const AliasMove& m : *moves) list.push_back(ToJson(m));
    std::cout << nlohmann::json{{"serial", a.serial}, {"events", list}}.dump(2) << '\n';
    return kExitOk;
  }
  Table t({"id", "at", "alias", "from", "to", "actor"});
  for (const AliasMove& m : *moves) {
    t.AddRow({std::to_string(m.id), TimeText(m.at), m.alias, VersionText(m.from_version),
              VersionText(m.to_version), m.actor});
  }
  t.Print(std::cout);
  return kExitOk;
}

// models export --format mat: the model's weights and normalisation and its
// registry metadata (docs/MATLAB.md).
int WriteExportMat(const ModelsArgs& a, const ExportedModelFile& exported) {
  std::string path = a.out;
  if (path.empty()) {
    path = exported.file_name.substr(0, exported.file_name.rfind('.')) + ".mat";
  }
  absl::StatusOr<matlab::MatValue> variables = ExportFileMat(exported.file_bytes);
  if (!variables.ok()) return Fail(variables.status());
  if (absl::Status s = WriteVerbMat(path, "models export", *variables); !s.ok()) return Fail(s);
  if (a.remote.json) {
    std::cout << nlohmann::json{{"file", path}, {"model", ToJson(exported.info)}}.dump(2) << '\n';
  } else {
    std::cout << "exported " << exported.info.serial << " version " << exported.info.version
              << " to " << path << '\n';
  }
  return kExitOk;
}

int RunExport(Client& client, const ModelsArgs& a) {
  absl::StatusOr<ModelSelector> selector = SelectorFromFlags(a.selector);
  if (!selector.ok()) return Fail(selector.status());
  absl::StatusOr<ExportedModelFile> exported = client.ExportModel(a.serial, *selector);
  if (!exported.ok()) return Fail(exported.status());
  if (a.format == "mat") return WriteExportMat(a, *exported);
  const std::string path = a.out.empty() ? exported->file_name : a.out;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(exported->file_bytes.data(), static_cast<std::streamsize>(exported->file_bytes.size()));
  out.close();
  if (!out) return Fail(absl::PermissionDeniedError("cannot write '" + path + "'"));
  if (a.remote.json) {
    nlohmann::json j{
        {"file", path}, {"bytes", exported->file_bytes.size()}, {"model", ToJson(exported->info)}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "exported " << exported->info.serial << " version " << exported->info.version
              << " to " << path << " (" << exported->file_bytes.size() << " bytes)\n";
  }
  return kExitOk;
}

// `models import [SERIAL] FILE` (alias `push`): without SERIAL, the serial
// the file carries.
int RunImport(Client& client, const ModelsArgs& args) {
  ModelsArgs a = args;
  if (a.import_args.size() == 2) {
    a.serial = a.import_args[0];
    a.file = a.import_args[1];
  } else {
    a.file = a.import_args.at(0);
  }
  if (!a.serial.empty() && !args.serial.empty() && a.serial != args.serial) {
    return Fail(absl::InvalidArgumentError("the serial is given twice, as '" + args.serial +
                                           "' and '" + a.serial + "'"));
  }
  if (a.serial.empty()) a.serial = args.serial;
  absl::StatusOr<std::string> bytes = ReadFile(a.file);
  if (!bytes.ok()) return Fail(absl::NotFoundError("cannot open '" + a.file + "'"));
  if (a.serial.empty()) {
    absl::StatusOr<ModelFile> file = DecodeModelFile(*bytes);
    if (!file.ok()) {
      return Fail(absl::Status(file.status().code(),
                               absl::StrCat("'", a.file, "': ", file.status().message())));
    }
    a.serial = file->file.serial;
  }
  absl::StatusOr<ImportResult> imported = client.ImportModel(a.serial, *bytes, a.alias);
  if (!imported.ok()) return Fail(imported.status());
  if (a.remote.json) {
    nlohmann::json j{{"model", ToJson(imported->info)},
                     {"source_version", imported->source_version},
                     {"alias_set", a.alias}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "imported " << a.file << " as " << imported->info.serial << " version "
              << imported->info.version
              << (imported->source_version == 0
                      ? std::string(" (a model trained offline)")
                      : absl::StrCat(" (version ", imported->source_version,
                                     " where it was exported)"))
              << (a.alias.empty() ? "" : ", alias " + a.alias) << '\n';
  }
  return kExitOk;
}

int RunDelete(Client& client, const ModelsArgs& a) {
  absl::Status s = client.DeleteModel(a.serial, a.version);
  if (!s.ok()) return Fail(s);
  if (a.remote.json) {
    std::cout << nlohmann::json{{"serial", a.serial}, {"deleted_version", a.version}}.dump(2)
              << '\n';
  } else {
    std::cout << "deleted " << a.serial << " version " << a.version << '\n';
  }
  return kExitOk;
}

int RunGyrosList(Client& client, const ModelsArgs& a) {
  absl::StatusOr<std::vector<GyroSummary>> gyros = client.ListAllGyros();
  if (!gyros.ok()) return Fail(gyros.status());
  if (a.remote.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const GyroSummary& g : *gyros) list.push_back(ToJson(g));
    std::cout << nlohmann::json{{"gyros", list}}.dump(2) << '\n';
    return kExitOk;
  }
  Table t({"serial", "versions", "latest", "created_at"});
  for (const GyroSummary& g : *gyros) {
    t.AddRow({g.serial, std::to_string(g.num_versions), VersionText(g.latest_version),
              TimeText(g.created_at)});
  }
  t.Print(std::cout);
  return kExitOk;
}

}  // namespace

void AddModelsCommands(CLI::App& app, int* exit_code) {
  CLI::App* models = app.add_subcommand("models", "model versions in gyrocomp-server's registry");
  models->require_subcommand(1);

  auto list = std::make_shared<ModelsArgs>();
  AddSerial(AddVerb(models, "list", "versions of a gyro, newest first", list, exit_code, RunList),
            list.get());

  auto show = std::make_shared<ModelsArgs>();
  CLI::App* show_cmd = AddVerb(models, "show", "one version's metadata, aliases and report", show,
                               exit_code, RunShow);
  AddSerial(show_cmd, show.get());
  AddSelectorFlags(show_cmd, &show->selector);

  auto promote = std::make_shared<ModelsArgs>();
  promote->alias = "production";
  CLI::App* promote_cmd =
      AddVerb(models, "promote", "point an alias (default production) at a version", promote,
              exit_code, RunPromote);
  AddSerial(promote_cmd, promote.get());
  promote_cmd->add_option("version", promote->version, "version to point at")->required();
  promote_cmd->add_option("--alias", promote->alias, "alias to move")->capture_default_str();
  promote_cmd->add_option("--expect", promote->expect,
                          "only if the alias points at this version now (0: must not exist)");

  auto history = std::make_shared<ModelsArgs>();
  CLI::App* history_cmd =
      AddVerb(models, "history", "every alias move, oldest first", history, exit_code, RunHistory);
  AddSerial(history_cmd, history.get());
  history_cmd->add_option("--alias", history->alias, "only this alias");

  auto exp = std::make_shared<ModelsArgs>();
  CLI::App* export_cmd =
      AddVerb(models, "export", "write a version to a portable .gyroexp model file (alias: pull)",
              exp, exit_code, RunExport);
  export_cmd->alias("pull");
  AddSerial(export_cmd, exp.get());
  AddSelectorFlags(export_cmd, &exp->selector);
  export_cmd->add_option("--out", exp->out, "file to write (default: the suggested name)");
  AddFormatOption(export_cmd, &exp->format, {"gyroexp", "mat"},
                  "gyroexp, or mat: the model's weights, normalisation and metadata as a MATLAB "
                  "file (docs/MATLAB.md)");

  auto imp = std::make_shared<ModelsArgs>();
  CLI::App* import_cmd =
      AddVerb(models, "import",
              "store a model file (models export, gyrocomp fit) as the gyro's next version "
              "(alias: push)",
              imp, exit_code, RunImport);
  import_cmd->alias("push");
  import_cmd->add_option("--serial", imp->serial, "gyro serial (default: the file's)");
  import_cmd->add_option("args", imp->import_args, "[SERIAL] FILE: the model file to store")
      ->required()
      ->expected(1, 2);
  import_cmd->add_option("--alias", imp->alias, "alias to point at the imported version");

  auto del = std::make_shared<ModelsArgs>();
  CLI::App* delete_cmd =
      AddVerb(models, "delete", "delete a version no alias points at", del, exit_code, RunDelete);
  AddSerial(delete_cmd, del.get());
  delete_cmd->add_option("version", del->version, "version to delete")->required();

  AddModelsCompareCommand(models, exit_code);
}

void AddGyrosCommands(CLI::App& app, int* exit_code) {
  CLI::App* gyros = app.add_subcommand("gyros", "gyros in gyrocomp-server's registry");
  gyros->require_subcommand(1);
  auto list = std::make_shared<ModelsArgs>();
  AddVerb(gyros, "list", "every gyro with at least one version", list, exit_code, RunGyrosList);
  AddScaleFactorCommands(gyros, exit_code);
}

}  // namespace gyrocomp::cli
