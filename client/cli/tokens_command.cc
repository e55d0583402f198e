// gyrocomp tokens add: a new caller in gyrocomp-server's tokens file.

#include <iostream>
#include <memory>
#include <string>

#include "client/cli/exit_codes.h"
#include "client/cli/offline_verbs.h"
#include "client/cli/tokens_file.h"

namespace gyrocomp::cli {
namespace {

struct TokensAddArgs {
  std::string file;
  std::string role;
  std::string name;
};

int RunTokensAdd(const TokensAddArgs& a) {
  absl::StatusOr<std::string> token = AddTokenToFile(a.file, a.role, a.name);
  if (!token.ok()) return Fail(token.status());
  // The token is shown this once; the server keeps only its digest.
  std::cout << *token << '\n';
  std::cerr << "added " << a.role << " \"" << a.name << "\" to " << a.file
            << " (the server reads it at start)\n";
  return kExitOk;
}

}  // namespace

void AddTokensCommand(CLI::App& app, int* exit_code) {
  CLI::App* tokens = app.add_subcommand("tokens", "manage gyrocomp-server's bearer tokens file");
  tokens->require_subcommand(1);
  auto args = std::make_shared<TokensAddArgs>();
  CLI::App* add = tokens->add_subcommand(
      "add", "append a new random token to the tokens file (created with mode 0600) and print it");
  add->add_option("--file", args->file, "the tokens file")->required();
  add->add_option("--role", args->role, "station, navigation or admin")->required();
  add->add_option("--name", args->name, "who the token is for (in logs and alias history)")
      ->required();
  add->callback([args, exit_code] { *exit_code = RunTokensAdd(*args); });
}

}  // namespace gyrocomp::cli
