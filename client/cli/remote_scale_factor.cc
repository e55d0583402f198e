// gyrocomp gyros scale-factor SERIAL and gyrocomp gyros set-scale-factor
// SERIAL: a gyro's scale factor (Hz of beat frequency per deg/h) and its
// history in gyrocomp-server's registry.

#include <iostream>
#include <memory>

#include "client/cli/exit_codes.h"
#include "client/cli/remote_connection.h"
#include "client/cli/remote_json.h"
#include "client/cli/remote_verbs.h"
#include "client/cli/table.h"

namespace gyrocomp::cli {
namespace {

struct ScaleFactorArgs {
  RemoteFlags remote;
  std::string serial;
  double hz_per_deg_per_h = 0.0;
  double arcsec_per_pulse = 0.0;
  bool clear = false;
};

std::string ValueText(double hz_per_deg_per_h) {
  return hz_per_deg_per_h > 0.0 ? Sci(hz_per_deg_per_h, 10) : "-";
}

nlohmann::json ChangeJson(const ScaleFactorChange& c) {
  auto value = [](double v) { return v > 0.0 ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"id", c.id},
          {"serial", c.serial},
          {"from_hz_per_deg_per_h", value(c.from_hz_per_deg_per_h)},
          {"to_hz_per_deg_per_h", value(c.to_hz_per_deg_per_h)},
          {"actor", c.actor},
          {"at", TimeText(c.at)}};
}

int RunShow(Client& client, const ScaleFactorArgs& a) {
  absl::StatusOr<GyroScaleFactor> s = client.GetScaleFactor(a.serial);
  if (!s.ok()) return Fail(s.status());
  if (a.remote.json) {
    nlohmann::json history = nlohmann::json::array();
    for (const ScaleFactorChange& c : s->history) history.push_back(ChangeJson(c));
    const bool has = s->hz_per_deg_per_h > 0.0;
    std::cout << nlohmann::json{{"serial", a.serial},
                                {"hz_per_deg_per_h", has ? nlohmann::json(s->hz_per_deg_per_h)
                                                         : nlohmann::json(nullptr)},
                                {"arcsec_per_pulse", has ? nlohmann::json(s->arcsec_per_pulse)
                                                         : nlohmann::json(nullptr)},
                                {"history", history}}
                     .dump(2)
              << '\n';
    return kExitOk;
  }
  if (s->hz_per_deg_per_h > 0.0) {
    std::cout << a.serial << ": scale factor " << Sci(s->hz_per_deg_per_h, 10) << " Hz per deg/h ("
              << Sci(s->arcsec_per_pulse, 10) << " arcsec/pulse)\n";
  } else {
    std::cout << a.serial << ": no scale factor (rates in Hz only)\n";
  }
  Table t({"id", "at", "from_hz_per_deg_h", "to_hz_per_deg_h", "actor"});
  for (const ScaleFactorChange& c : s->history) {
    t.AddRow({std::to_string(c.id), TimeText(c.at), ValueText(c.from_hz_per_deg_per_h),
              ValueText(c.to_hz_per_deg_per_h), c.actor});
  }
  t.Print(std::cout);
  return kExitOk;
}

int RunSet(Client& client, const ScaleFactorArgs& a) {
  absl::StatusOr<ScaleFactorChange> c =
      client.SetScaleFactor(a.serial, a.hz_per_deg_per_h, a.arcsec_per_pulse, a.clear);
  if (!c.ok()) return Fail(c.status());
  if (a.remote.json) {
    std::cout << ChangeJson(*c).dump(2) << '\n';
    return kExitOk;
  }
  std::cout << a.serial << ": scale factor " << ValueText(c->from_hz_per_deg_per_h) << " -> "
            << ValueText(c->to_hz_per_deg_per_h) << " Hz per deg/h (change " << c->id << ")\n";
  return kExitOk;
}

CLI::App* AddScaleFactorVerb(CLI::App* gyros, const std::string& name, const std::string& help,
                             int* exit_code, int (*run)(Client&, const ScaleFactorArgs&),
                             std::shared_ptr<ScaleFactorArgs> args) {
  CLI::App* cmd = gyros->add_subcommand(name, help);
  AddRemoteFlags(cmd, &args->remote);
  cmd->add_option("serial,--serial", args->serial, "gyro serial number")->required();
  cmd->callback([args, exit_code, run] {
    absl::StatusOr<std::unique_ptr<Client>> client = ConnectFromFlags(args->remote);
    *exit_code = client.ok() ? run(**client, *args) : FailConnect(client.status());
  });
  return cmd;
}

}  // namespace

void AddScaleFactorCommands(CLI::App* gyros, int* exit_code) {
  AddScaleFactorVerb(gyros, "scale-factor", "a gyro's scale factor and its history", exit_code,
                     RunShow, std::make_shared<ScaleFactorArgs>());
  auto set = std::make_shared<ScaleFactorArgs>();
  CLI::App* cmd = AddScaleFactorVerb(gyros, "set-scale-factor",
                                     "set or clear a gyro's scale factor (admin or station)",
                                     exit_code, RunSet, set);
  CLI::Option_group* value = cmd->add_option_group("value");
  value->add_option("--hz-per-deg-per-h", set->hz_per_deg_per_h, "Hz of beat frequency per deg/h");
  value->add_option("--arcsec-per-pulse", set->arcsec_per_pulse,
                    "arcsec per pulse (1 / Hz per deg/h)");
  value->add_flag("--clear", set->clear, "remove the scale factor");
  value->require_option(1);
}

}  // namespace gyrocomp::cli
