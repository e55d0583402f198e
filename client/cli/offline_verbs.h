#ifndef GYROCOMP_CLIENT_CLI_OFFLINE_VERBS_H_
#define GYROCOMP_CLIENT_CLI_OFFLINE_VERBS_H_

#include "CLI/CLI.hpp"

namespace gyrocomp::cli {

// One function per offline verb (docs/CLI.md).
void AddSimulateCommand(CLI::App& app, int* exit_code);
void AddFitCommand(CLI::App& app, int* exit_code);
void AddApplyCommand(CLI::App& app, int* exit_code);
void AddScoreCommand(CLI::App& app, int* exit_code);
void AddSweepCommand(CLI::App& app, int* exit_code);
void AddReproduceCommand(CLI::App& app, int* exit_code);
// tokens add: writes the server's tokens file (client/cli/tokens_file.h).
void AddTokensCommand(CLI::App& app, int* exit_code);
// plot: SVG/PNG report figures (core/plot).
void AddPlotCommand(CLI::App& app, int* exit_code);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_OFFLINE_VERBS_H_
