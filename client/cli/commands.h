#ifndef GYROCOMP_CLIENT_CLI_COMMANDS_H_
#define GYROCOMP_CLIENT_CLI_COMMANDS_H_

#include "CLI/CLI.hpp"

namespace gyrocomp::cli {

// Each Add*Commands registers its subcommands on `app`. A subcommand's
// callback stores its exit code (cli/exit_codes.h) in *exit_code.

// Offline verbs: simulate, fit, apply, score, sweep, reproduce, tokens.
void AddOfflineCommands(CLI::App& app, int* exit_code);

// Remote verbs against gyrocomp-server: train, compensate, evaluate,
// models ..., gyros ....
void AddRemoteCommands(CLI::App& app, int* exit_code);

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_COMMANDS_H_
