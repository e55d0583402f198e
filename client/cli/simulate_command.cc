#include <iostream>
#include <optional>

#include "client/cli/exit_codes.h"
#include "client/cli/offline_verbs.h"
#include "core/data/csv.h"
#include "sim/simulator.h"

namespace gyrocomp::cli {
namespace {

struct SimulateArgs {
  std::string serial;
  std::string scenario;
  std::uint64_t seed = 1;
  std::optional<double> duration_s;
  double sample_period_s = 1.0;
  std::string profile = "easy";
  std::string out;
};

int RunSimulate(const SimulateArgs& a) {
  auto scenario = sim::ParseScenario(a.scenario);
  if (!scenario.ok()) return Fail(scenario.status());
  auto profile = sim::ParseSimProfile(a.profile);
  if (!profile.ok()) return Fail(profile.status());
  sim::SimOptions options;
  options.profile = *profile;
  options.duration_s = a.duration_s;
  options.sample_period_s = a.sample_period_s;
  auto simulated = sim::Simulate(a.serial, *scenario, a.seed, options);
  if (!simulated.ok()) return Fail(simulated.status());
  if (absl::Status s = WriteCsvFile(a.out, simulated->record); !s.ok()) return Fail(s);
  std::cerr << "simulated " << simulated->record.size() << " samples of " << a.serial << " ("
            << a.scenario << ", " << a.profile << " profile, seed " << a.seed << ") into " << a.out
            << '\n';
  return kExitOk;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "write a simulated bench record as CSV");
  cmd->add_option("--serial", args->serial, "gyro serial number (selects the gyro)")->required();
  cmd->add_option("--scenario", args->scenario, "startup | modehop | current")->required();
  cmd->add_option("--seed", args->seed, "realisation seed (default 1)");
  cmd->add_option("--duration-s", args->duration_s, "record length, seconds");
  cmd->add_option("--sample-period-s", args->sample_period_s, "sample period, seconds (default 1)");
  cmd->add_option("--profile", args->profile,
                  "easy | hard: the original bench, or one with a real monitor's faults, "
                  "flicker and wider physics (docs/SIMULATOR.md; default easy)");
  cmd->add_option("--out", args->out, "CSV file to write")->required();
  cmd->callback([args, exit_code] { *exit_code = RunSimulate(*args); });
}

}  // namespace gyrocomp::cli
