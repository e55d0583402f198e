// gyrocomp: the command-line tool for people at a bench. See docs/CLI.md.

#include "CLI/CLI.hpp"
#include "client/cli/commands.h"
#include "client/cli/exit_codes.h"
#include "version/version.h"

int main(int argc, char** argv) {
  CLI::App app{"gyrocomp: laser-gyro bias compensation from light intensity"};
  app.require_subcommand(1);
  app.set_version_flag("--version", gyrocomp::VersionLine("gyrocomp"));
  int exit_code = gyrocomp::cli::kExitOk;
  gyrocomp::cli::AddOfflineCommands(app, &exit_code);
  gyrocomp::cli::AddRemoteCommands(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : gyrocomp::cli::kExitUsage;
  }
  return exit_code;
}
