#ifndef GYROCOMP_CLIENT_CLI_REMOTE_VERBS_H_
#define GYROCOMP_CLIENT_CLI_REMOTE_VERBS_H_

#include "CLI/CLI.hpp"

namespace gyrocomp::cli {

// One function per remote verb or verb group (docs/CLI_REMOTE.md).
void AddTrainCommand(CLI::App& app, int* exit_code);
void AddCompensateCommand(CLI::App& app, int* exit_code);
void AddEvaluateCommand(CLI::App& app, int* exit_code);
void AddModelsCommands(CLI::App& app, int* exit_code);
void AddGyrosCommands(CLI::App& app, int* exit_code);
// gyros scale-factor / set-scale-factor, under the gyros group.
void AddScaleFactorCommands(CLI::App* gyros, int* exit_code);
// `models compare` (remote_models_compare.cc).
void AddModelsCompareCommand(CLI::App* models, int* exit_code);
void AddHealthCommand(CLI::App& app, int* exit_code);
void AddAlarmsCommands(CLI::App& app, int* exit_code);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_REMOTE_VERBS_H_
