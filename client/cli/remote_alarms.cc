// gyrocomp alarms list [PREFIX] and gyrocomp alarms watch [PREFIX]: the
// drift alarms of Compensate streams (gyrocomp.v1.Monitoring).

#include <iostream>
#include <memory>

#include "client/cli/exit_codes.h"
#include "client/cli/remote_connection.h"
#include "client/cli/remote_json.h"
#include "client/cli/remote_verbs.h"
#include "client/cli/table.h"
#include "nlohmann/json.hpp"

namespace gyrocomp::cli {
namespace {

struct AlarmsArgs {
  RemoteFlags remote;
  std::string prefix;
  int limit = 0;
  double for_s = 0.0;  // watch: 0 = until interrupted
  int count = 0;       // watch: stop after this many; 0 = no limit
};

nlohmann::json AlarmJson(const DriftAlarmInfo& a) {
  const DriftEvidence& e = a.evidence;
  return {{"id", a.id},
          {"at", TimeText(a.at)},
          {"serial", a.serial},
          {"version", a.version},
          {"peer", a.peer},
          {"raised", a.raised},
          {"window_start_t_s", e.window_start_t_s},
          {"window_end_t_s", e.window_end_t_s},
          {"blocks", e.blocks},
          {"gain", e.gain},
          {"gain_se", e.gain_se},
          {"z", e.z},
          {"tolerance", e.tolerance},
          {"threshold", e.threshold},
          {"excitation_hz", e.excitation_hz},
          {"residual_sigma_hz", e.residual_sigma_hz}};
}

const std::vector<std::string> kColumns = {"id",   "at", "serial", "version",  "event",
                                           "gain", "se", "z",      "window_s", "peer"};

std::vector<std::string> AlarmRow(const DriftAlarmInfo& a) {
  const DriftEvidence& e = a.evidence;
  return {std::to_string(a.id),
          TimeText(a.at),
          a.serial,
          std::to_string(a.version),
          a.raised ? "RAISED" : "cleared",
          Fixed(e.gain, 3),
          Fixed(e.gain_se, 3),
          Fixed(e.z, 2),
          Fixed(e.window_start_t_s, 0) + ".." + Fixed(e.window_end_t_s, 0),
          a.peer};
}

int RunList(Client& client, const AlarmsArgs& a) {
  absl::StatusOr<std::vector<DriftAlarmInfo>> alarms = client.ListAlarms(a.prefix, a.limit);
  if (!alarms.ok()) return Fail(alarms.status());
  if (a.remote.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const DriftAlarmInfo& x : *alarms) out.push_back(AlarmJson(x));
    std::cout << out.dump(2) << '\n';
    return kExitOk;
  }
  Table t(kColumns);
  for (const DriftAlarmInfo& x : *alarms) t.AddRow(AlarmRow(x));
  t.Print(std::cout);
  return kExitOk;
}

// One line per alarm as it comes (JSON lines with --json).
int RunWatch(Client& client, const AlarmsArgs& a) {
  int seen = 0;
  const absl::Duration duration = a.for_s > 0.0 ? absl::Seconds(a.for_s) : absl::InfiniteDuration();
  absl::Status s = client.WatchAlarms(
      a.prefix,
      [&](const DriftAlarmInfo& x) {
        if (a.remote.json) {
          std::cout << AlarmJson(x).dump() << std::endl;
        } else {
          const std::vector<std::string> row = AlarmRow(x);
          for (std::size_t i = 0; i < row.size(); ++i) {
            std::cout << (i ? " " : "") << kColumns[i] << "=" << row[i];
          }
          std::cout << std::endl;
        }
        return a.count == 0 || ++seen < a.count;
      },
      duration);
  return s.ok() ? kExitOk : Fail(s);
}

CLI::App* AddVerb(CLI::App* group, const std::string& name, const std::string& help, int* exit_code,
                  int (*run)(Client&, const AlarmsArgs&), std::shared_ptr<AlarmsArgs> args) {
  CLI::App* cmd = group->add_subcommand(name, help);
  AddRemoteFlags(cmd, &args->remote);
  cmd->add_option("prefix", args->prefix, "only serials starting with this (default: all)");
  cmd->callback([args, exit_code, run] {
    absl::StatusOr<std::unique_ptr<Client>> client = ConnectFromFlags(args->remote);
    *exit_code = client.ok() ? run(**client, *args) : FailConnect(client.status());
  });
  return cmd;
}

}  // namespace

void AddAlarmsCommands(CLI::App& app, int* exit_code) {
  CLI::App* group = app.add_subcommand("alarms", "drift alarms of Compensate streams");
  group->require_subcommand(1);
  auto list_args = std::make_shared<AlarmsArgs>();
  CLI::App* list = AddVerb(group, "list", "the server's latest alarms, newest first", exit_code,
                           RunList, list_args);
  list->add_option("--limit", list_args->limit, "at most this many (1..1000; default 100)");
  auto watch_args = std::make_shared<AlarmsArgs>();
  CLI::App* watch = AddVerb(group, "watch", "print every later alarm as it is raised or cleared",
                            exit_code, RunWatch, watch_args);
  watch->add_option("--for", watch_args->for_s, "stop after this many seconds (default: never)");
  watch->add_option("--count", watch_args->count, "stop after this many alarms");
}

}  // namespace gyrocomp::cli
