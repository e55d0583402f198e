// Registers the remote verbs; each lives in its own remote_*.cc.

#include "client/cli/commands.h"
#include "client/cli/remote_verbs.h"

namespace gyrocomp::cli {

void AddRemoteCommands(CLI::App& app, int* exit_code) {
  AddTrainCommand(app, exit_code);
  AddCompensateCommand(app, exit_code);
  AddEvaluateCommand(app, exit_code);
  AddModelsCommands(app, exit_code);
  AddGyrosCommands(app, exit_code);
  AddHealthCommand(app, exit_code);
  AddAlarmsCommands(app, exit_code);
}

}  // namespace gyrocomp::cli
