// gyrocomp tokens add: the tokens file it writes is 0600 under any umask,
// refused when others may read it, and the real server accepts its tokens
// with their roles.

#include <sys/stat.h>

#include <fstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/client/remote/cli_runner.h"
#include "tests/testutil/file_mode.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::CliResult;
using ::gyrocomp::testing::Env;
using ::gyrocomp::testing::FileMode;
using ::gyrocomp::testing::RunCli;
using ::gyrocomp::testing::ServerProcess;
using ::gyrocomp::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

std::string Token(const CliResult& r) {
  std::string out = r.out;
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

TEST(TokensCliTest, AddCreatesAPrivateFileTheServerAccepts) {
  TempDir dir;
  const std::string tokens = dir.File("tokens");
  // The child inherits the most permissive umask.
  const mode_t old_umask = ::umask(0);
  CliResult station =
      RunCli({"tokens", "add", "--file", tokens, "--role", "station", "--name", "bench-3"});
  ::umask(old_umask);
  ASSERT_EQ(station.exit_code, 0) << station.err;
  EXPECT_THAT(Token(station), MatchesRegex("[0-9a-f]{32}"));
  EXPECT_EQ(FileMode(tokens), 0600u);
  CliResult admin = RunCli({"tokens", "add", "--file", tokens, "--role", "admin", "--name", "ops"});
  ASSERT_EQ(admin.exit_code, 0) << admin.err;
  EXPECT_NE(Token(admin), Token(station));
  EXPECT_EQ(FileMode(tokens), 0600u);

  // Refusals: a name already there, an unknown role, a file others may read.
  CliResult again = RunCli({"tokens", "add", "--file", tokens, "--role", "admin", "--name", "ops"});
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_THAT(again.err, HasSubstr("already in"));
  CliResult role = RunCli({"tokens", "add", "--file", tokens, "--role", "root", "--name", "x"});
  EXPECT_EQ(role.exit_code, 2) << role.err;
  const std::string shared = dir.File("shared");
  std::ofstream(shared) << "# shared\n";
  ASSERT_EQ(::chmod(shared.c_str(), 0644), 0);
  CliResult readable =
      RunCli({"tokens", "add", "--file", shared, "--role", "admin", "--name", "x"});
  EXPECT_EQ(readable.exit_code, 4) << readable.err;
  EXPECT_THAT(readable.err, HasSubstr("mode 0644"));

  // The server takes the file as written, with each token's role.
  ServerProcess::Options options;
  options.extra_args = {"--tokens", tokens};
  GYRO_ASSERT_OK_AND_ASSIGN(auto server, ServerProcess::Start(options));
  const Env env = {{"GYROCOMP_SERVER", server->address()}};
  Env as_station = env;
  as_station["GYROCOMP_TOKEN"] = Token(station);
  CliResult list = RunCli({"gyros", "list"}, as_station);
  EXPECT_EQ(list.exit_code, 0) << list.err;
  CliResult promote = RunCli({"models", "promote", "GYRO-NONE", "1"}, as_station);
  EXPECT_EQ(promote.exit_code, 6) << promote.err;  // a station may not move production
  Env as_admin = env;
  as_admin["GYROCOMP_TOKEN"] = Token(admin);
  promote = RunCli({"models", "promote", "GYRO-NONE", "1"}, as_admin);
  EXPECT_EQ(promote.exit_code, 3) << promote.err;          // allowed; there is no such gyro
  EXPECT_EQ(RunCli({"gyros", "list"}, env).exit_code, 6);  // no token
}

}  // namespace
}  // namespace gyrocomp
