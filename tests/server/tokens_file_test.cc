// File modes: the server refuses a tokens file that group or others may
// read (or only warns when told to); the TLS key's rule is the same check
// (tls_auth_test.cc), and the registry files the real
// server creates (the database, its -wal and -shm) are 0600 even under a
// permissive umask.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/private_file.h"
#include "server/rpc/auth.h"
#include "tests/server/test_certificates.h"
#include "tests/server/test_server.h"
#include "tests/testutil/file_mode.h"
#include "tests/testutil/server_process.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr char kToken[] = "file-mode-token-0123456789";

std::string WriteTokens(const TempDir& dir, mode_t mode) {
  const std::string path = dir.File("tokens");
  WriteTokensFile(path, std::string(kToken) + " admin ops\n");
  EXPECT_EQ(::chmod(path.c_str(), mode), 0);
  return path;
}

TEST(TokensFileModeTest, OnlyOwnerOnlyModesPass) {
  TempDir dir;
  for (mode_t mode : {0600, 0400}) {
    EXPECT_THAT(CheckTokensFileMode(WriteTokens(dir, mode)), IsOk()) << std::oct << mode;
  }
  for (mode_t mode : {0644, 0640, 0604, 0620, 0602, 0660, 0666}) {
    const std::string path = WriteTokens(dir, mode);
    char octal[8];
    std::snprintf(octal, sizeof(octal), "%04o", static_cast<unsigned>(mode));
    EXPECT_THAT(CheckTokensFileMode(path),
                StatusIs(absl::StatusCode::kFailedPrecondition,
                         AllOf(HasSubstr(path), HasSubstr(octal), HasSubstr("chmod 600"))))
        << octal;
  }
  EXPECT_THAT(CheckTokensFileMode(dir.File("missing")), StatusIs(absl::StatusCode::kNotFound));
}

TEST(SecretFileModeTest, TheMessageNamesTheFileItsSecretAndBothFixes) {
  TempDir dir;
  const std::string path = WriteTokens(dir, 0660);
  const auto key = [](const std::string& p) {
    return SecretFile{.path = p,
                      .what = "TLS key",
                      .secret = "the server's private key",
                      .allow_flag = "--allow-readable-tls-key"};
  };
  EXPECT_THAT(
      CheckPrivateFileMode(key(path)),
      StatusIs(absl::StatusCode::kFailedPrecondition,
               AllOf(HasSubstr("TLS key " + path + " has mode 0660"),
                     HasSubstr("the server's private key"), HasSubstr("\"chmod 600 " + path + "\""),
                     HasSubstr("--allow-readable-tls-key to only warn"))));
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  EXPECT_THAT(CheckPrivateFileMode(key(path)), IsOk());
  // A link to a private file is the file's mode that counts.
  const std::string link = dir.File("key-link");
  std::filesystem::create_symlink(path, link);
  EXPECT_THAT(CheckPrivateFileMode(key(link)), IsOk());
  EXPECT_THAT(CheckPrivateFileMode(key(dir.File("none"))),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("TLS key " + dir.File("none"))));
}

TEST(TokensFileModeTest, ServerRefusesAReadableTokensFileUnlessToldToWarn) {
  TempDir dir;
  ServerOptions options = TestOptions(dir);
  options.tokens_path = WriteTokens(dir, 0644);
  {
    TestServer refused(options);
    EXPECT_EQ(refused.start_status().code(), absl::StatusCode::kFailedPrecondition);
    EXPECT_THAT(std::string(refused.start_status().message()),
                AllOf(HasSubstr("0644"), HasSubstr("--allow-readable-tokens-file")));
  }
  options.allow_readable_tokens_file = true;
  TestServer warned(options);
  ASSERT_TRUE(warned.ok()) << warned.start_status();
  // And the tokens still count.
  auto registry = v1::Registry::NewStub(warned.Channel());
  grpc::ClientContext context;
  v1::ListGyrosResponse response;
  EXPECT_EQ(registry->ListGyros(&context, v1::ListGyrosRequest(), &response).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
}

TEST(TokensFileModeTest, TheBinaryExitsNamingTheModeWarnsWhenToldAndStartsOnceItIsPrivate) {
  TempDir dir;
  const std::string tokens = WriteTokens(dir, 0640);
  {
    ServerProcess refused(dir, "readable", {"--tokens", tokens});
    EXPECT_FALSE(refused.running());
    EXPECT_THAT(ReadText(refused.log_path()),
                AllOf(HasSubstr("tokens file"), HasSubstr("mode 0640"), HasSubstr("chmod 600")));
  }
  {
    // Told to, it starts and says so loudly (a warning at the default
    // --log-level warn of the test).
    ServerProcess warned(dir, "warned", {"--tokens", tokens, "--allow-readable-tokens-file"});
    EXPECT_TRUE(warned.running()) << ReadText(warned.log_path());
    EXPECT_THAT(ReadText(warned.log_path()),
                AllOf(HasSubstr("event=tokens.readable"), HasSubstr("mode 0640"),
                      HasSubstr("accepted_by=--allow-readable-tokens-file")));
  }
  ASSERT_EQ(::chmod(tokens.c_str(), 0600), 0);
  ServerProcess started(dir, "private", {"--tokens", tokens});
  EXPECT_TRUE(started.running()) << ReadText(started.log_path());
}

TEST(RegistryFileModeTest, TheServerCreatesTheRegistryWalAndShmWithMode0600) {
  TempDir dir;
  const std::string registry = dir.File("var/registry.db");
  // The most permissive umask: the modes must not depend on it.
  const mode_t old_umask = ::umask(0);
  ServerProcess server(dir, "modes", {}, registry);
  ::umask(old_umask);
  ASSERT_TRUE(server.running()) << ReadText(server.log_path());
  auto compensation = v1::Compensation::NewStub(server.Channel());
  TrainCall trained =
      Train(*compensation, LinearSpec("GYRO-M"), RecordsToBatches(SimRecords("GYRO-M", 1, 3), 300));
  ASSERT_TRUE(trained.status.ok()) << trained.status.error_message();
  for (const std::string& path : {registry, registry + "-wal", registry + "-shm"}) {
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_EQ(FileMode(path), 0600u) << path;
  }
  EXPECT_EQ(FileMode(dir.File("var")), 0700u);
}

}  // namespace
}  // namespace gyrocomp::testing
