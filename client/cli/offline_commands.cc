// Registers the offline verbs; each lives in its own *_command.cc.

#include "client/cli/commands.h"
#include "client/cli/offline_verbs.h"

namespace gyrocomp::cli {

void AddOfflineCommands(CLI::App& app, int* exit_code) {
  AddSimulateCommand(app, exit_code);
  AddFitCommand(app, exit_code);
  AddApplyCommand(app, exit_code);
  AddScoreCommand(app, exit_code);
  AddSweepCommand(app, exit_code);
  AddReproduceCommand(app, exit_code);
  AddTokensCommand(app, exit_code);
  AddPlotCommand(app, exit_code);
}

}  // namespace gyrocomp::cli
