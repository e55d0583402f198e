#include "server/rpc/server_options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "server/rpc/server_exit_codes.h"
#include "tests/server/test_server.h"
#include "tests/testutil/status_matchers.h"

namespace gyrocomp {
namespace {

using ::gyrocomp::testing::IsOk;
using ::gyrocomp::testing::StatusIs;

TEST(ServerOptionsTest, Defaults) {
  const char* argv[] = {"gyrocomp-server"};
  ParsedCommandLine parsed = ParseCommandLine(1, argv);
  ASSERT_FALSE(parsed.exit_now);
  EXPECT_EQ(parsed.options.listen, "127.0.0.1:50051");
  EXPECT_EQ(parsed.options.registry_path, "./var/registry.db");
  EXPECT_THAT(ValidateServerOptions(parsed.options), IsOk());
}

TEST(ServerOptionsTest, ConfigFileWithFlagsWinning) {
  testing::TempDir dir;
  const std::string config = dir.File("server.conf");
  std::ofstream(config) << "# gyrocomp-server settings\n"
                        << "listen = 0.0.0.0:6000\n"
                        << "registry = \"/srv/gyro/registry.db\"\n"
                        << "tokens = /etc/gyro/tokens\n"
                        << "training-threads = 3\n"
                        << "max-batch-samples = 5000\n";
  const std::string config_flag = "--config=" + config;
  const char* argv[] = {"gyrocomp-server", config_flag.c_str(), "--listen", "127.0.0.1:7000"};
  ParsedCommandLine parsed = ParseCommandLine(4, argv);
  ASSERT_FALSE(parsed.exit_now);
  EXPECT_EQ(parsed.options.listen, "127.0.0.1:7000");
  EXPECT_EQ(parsed.options.registry_path, "/srv/gyro/registry.db");
  EXPECT_EQ(parsed.options.tokens_path, "/etc/gyro/tokens");
  EXPECT_EQ(parsed.options.engine.training_threads, 3);
  EXPECT_EQ(parsed.options.engine.limits.max_batch_samples, 5000);
}

// Sets an environment variable for one test and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = getenv(name)) old_ = old;
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_.has_value()) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(ServerOptionsTest, EnvNames) {
  EXPECT_EQ(ServerEnvName("listen"), "GYROCOMP_LISTEN");
  EXPECT_EQ(ServerEnvName("tls-client-ca"), "GYROCOMP_TLS_CLIENT_CA");
  EXPECT_EQ(ServerEnvName("max-batch-samples"), "GYROCOMP_MAX_BATCH_SAMPLES");
  EXPECT_EQ(ServerEnvName("config"), "");
  EXPECT_EQ(ServerEnvName("help"), "");
}

TEST(ServerOptionsTest, EnvironmentSetsEverySetting) {
  ScopedEnv listen("GYROCOMP_LISTEN", "0.0.0.0:6100");
  ScopedEnv registry("GYROCOMP_REGISTRY", "/var/lib/gyrocomp/registry.db");
  ScopedEnv tokens("GYROCOMP_TOKENS", "/run/secrets/tokens");
  ScopedEnv cert("GYROCOMP_TLS_CERT", "/etc/gyrocomp/server.pem");
  ScopedEnv ca("GYROCOMP_TLS_CLIENT_CA", "/etc/gyrocomp/ca.pem");
  ScopedEnv batch("GYROCOMP_MAX_BATCH_SAMPLES", "4000");
  ScopedEnv threads("GYROCOMP_TRAINING_THREADS", "5");
  ScopedEnv grace("GYROCOMP_SHUTDOWN_GRACE_S", "2.5");
  ScopedEnv level("GYROCOMP_LOG_LEVEL", "warn");
  ScopedEnv empty("GYROCOMP_PORT_FILE", "");
  const char* argv[] = {"gyrocomp-server"};
  ParsedCommandLine parsed = ParseCommandLine(1, argv);
  ASSERT_FALSE(parsed.exit_now);
  EXPECT_EQ(parsed.options.listen, "0.0.0.0:6100");
  EXPECT_EQ(parsed.options.registry_path, "/var/lib/gyrocomp/registry.db");
  EXPECT_EQ(parsed.options.tokens_path, "/run/secrets/tokens");
  EXPECT_EQ(parsed.options.tls_cert_path, "/etc/gyrocomp/server.pem");
  EXPECT_EQ(parsed.options.tls_client_ca_path, "/etc/gyrocomp/ca.pem");
  EXPECT_EQ(parsed.options.engine.limits.max_batch_samples, 4000);
  EXPECT_EQ(parsed.options.engine.training_threads, 5);
  EXPECT_DOUBLE_EQ(parsed.options.shutdown_grace_s, 2.5);
  EXPECT_EQ(parsed.options.log_level, "warn");
  EXPECT_EQ(parsed.options.port_file, "");
}

// The precedence table of server/README.md: flag > environment > config
// file > default, one setting per row.
TEST(ServerOptionsTest, FlagWinsOverEnvironmentWhichWinsOverConfigFile) {
  testing::TempDir dir;
  const std::string config = dir.File("server.conf");
  std::ofstream(config) << "listen = 0.0.0.0:5000\n"
                        << "registry = /srv/gyro/registry.db\n"
                        << "training-threads = 3\n"
                        << "model-cache = 7\n"
                        << "allow-readable-tls-key = false\n";
  ScopedEnv listen("GYROCOMP_LISTEN", "0.0.0.0:6100");
  ScopedEnv registry("GYROCOMP_REGISTRY", "/var/lib/gyrocomp/registry.db");
  ScopedEnv readable("GYROCOMP_ALLOW_READABLE_TLS_KEY", "true");
  ScopedEnv grace("GYROCOMP_SHUTDOWN_GRACE_S", "4");
  const std::string config_flag = "--config=" + config;
  const char* argv[] = {"gyrocomp-server", config_flag.c_str(), "--listen", "127.0.0.1:7000"};
  ParsedCommandLine parsed = ParseCommandLine(4, argv);
  ASSERT_FALSE(parsed.exit_now);
  // flag, environment and file: the flag.
  EXPECT_EQ(parsed.options.listen, "127.0.0.1:7000");
  // environment and file: the environment (also for a flag-type setting).
  EXPECT_EQ(parsed.options.registry_path, "/var/lib/gyrocomp/registry.db");
  EXPECT_TRUE(parsed.options.allow_readable_tls_key);
  // file only: the file.
  EXPECT_EQ(parsed.options.engine.training_threads, 3);
  EXPECT_EQ(parsed.options.engine.model_cache_capacity, 7u);
  // environment only: the environment.
  EXPECT_DOUBLE_EQ(parsed.options.shutdown_grace_s, 4.0);
  // none: the default.
  EXPECT_EQ(parsed.options.engine.training_queue, 16u);
  // A flag given as --name=value counts as given.
  const char* argv2[] = {"gyrocomp-server", "--registry=/tmp/x.db"};
  EXPECT_EQ(ParseCommandLine(2, argv2).options.registry_path, "/tmp/x.db");
}

TEST(ServerOptionsTest, LogLevelInAnyCaseFromFlagEnvironmentOrFile) {
  const char* flag_argv[] = {"gyrocomp-server", "--log-level", "DEBUG", "--log-format", "JSON"};
  ParsedCommandLine flag = ParseCommandLine(5, flag_argv);
  ASSERT_FALSE(flag.exit_now);
  EXPECT_EQ(flag.options.log_level, "debug");
  EXPECT_EQ(flag.options.log_format, "json");
  {
    ScopedEnv level("GYROCOMP_LOG_LEVEL", "INFO");
    const char* argv[] = {"gyrocomp-server"};
    ParsedCommandLine env = ParseCommandLine(1, argv);
    ASSERT_FALSE(env.exit_now);
    EXPECT_EQ(env.options.log_level, "info");
  }
  testing::TempDir dir;
  std::ofstream(dir.File("server.conf")) << "log-level = Warn\n";
  const std::string config_flag = "--config=" + dir.File("server.conf");
  const char* file_argv[] = {"gyrocomp-server", config_flag.c_str()};
  EXPECT_EQ(ParseCommandLine(2, file_argv).options.log_level, "warn");
}

// The exit code ParseCommandLine asks for, or -1 when it does not exit.
int ExitCodeOf(std::vector<const char*> argv) {
  ParsedCommandLine parsed = ParseCommandLine(static_cast<int>(argv.size()), argv.data());
  return parsed.exit_now ? parsed.exit_code : -1;
}

TEST(ServerOptionsTest, UnknownLogLevelOrFormatIsAConfigError) {
  EXPECT_EQ(ExitCodeOf({"gyrocomp-server", "--log-level", "loud"}), kServerExitConfig);
  EXPECT_EQ(ExitCodeOf({"gyrocomp-server", "--log-format", "xml"}), kServerExitConfig);
}

TEST(ServerOptionsTest, VersionExitsZero) {
  EXPECT_EQ(ExitCodeOf({"gyrocomp-server", "--version"}), kServerExitOk);
}

TEST(ServerOptionsTest, SecuritySettingsFromFlagsConfigFileAndEnvironment) {
  const char* defaults_argv[] = {"gyrocomp-server"};
  ParsedCommandLine defaults = ParseCommandLine(1, defaults_argv);
  EXPECT_EQ(defaults.options.max_streams_per_client, 256);
  EXPECT_FALSE(defaults.options.allow_readable_tokens_file);
  EXPECT_FALSE(defaults.options.allow_readable_tls_key);

  const char* flags_argv[] = {"gyrocomp-server", "--max-streams-per-client", "8",
                              "--allow-readable-tokens-file"};
  ParsedCommandLine flags = ParseCommandLine(4, flags_argv);
  ASSERT_FALSE(flags.exit_now);
  EXPECT_EQ(flags.options.max_streams_per_client, 8);
  EXPECT_TRUE(flags.options.allow_readable_tokens_file);

  testing::TempDir dir;
  const std::string config = dir.File("server.conf");
  std::ofstream(config) << "max-streams-per-client = 12\nallow-readable-tokens-file = true\n";
  const std::string config_flag = "--config=" + config;
  const char* config_argv[] = {"gyrocomp-server", config_flag.c_str()};
  ParsedCommandLine from_file = ParseCommandLine(2, config_argv);
  ASSERT_FALSE(from_file.exit_now);
  EXPECT_EQ(from_file.options.max_streams_per_client, 12);
  EXPECT_TRUE(from_file.options.allow_readable_tokens_file);

  ScopedEnv streams("GYROCOMP_MAX_STREAMS_PER_CLIENT", "3");
  ScopedEnv readable("GYROCOMP_ALLOW_READABLE_TOKENS_FILE", "1");
  ScopedEnv readable_key("GYROCOMP_ALLOW_READABLE_TLS_KEY", "true");
  ParsedCommandLine from_env = ParseCommandLine(1, defaults_argv);
  ASSERT_FALSE(from_env.exit_now);
  EXPECT_EQ(from_env.options.max_streams_per_client, 3);
  EXPECT_TRUE(from_env.options.allow_readable_tokens_file);
  EXPECT_TRUE(from_env.options.allow_readable_tls_key);

  ServerOptions zero;
  zero.max_streams_per_client = 0;
  EXPECT_EQ(ValidateServerOptions(zero).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(ValidateServerOptions(zero).message()),
              ::testing::HasSubstr("max-streams-per-client"));
}

TEST(ServerOptionsTest, BadEnvironmentValueExits) {
  ScopedEnv threads("GYROCOMP_TRAINING_THREADS", "many");
  EXPECT_EQ(ExitCodeOf({"gyrocomp-server"}), kServerExitConfig);
}

TEST(ServerOptionsTest, UnknownFlagExits) {
  EXPECT_EQ(ExitCodeOf({"gyrocomp-server", "--no-such-flag"}), kServerExitConfig);
}

TEST(ServerOptionsTest, Loopback) {
  EXPECT_TRUE(IsLoopbackAddress("127.0.0.1:50051"));
  EXPECT_TRUE(IsLoopbackAddress("127.3.4.5:1"));
  EXPECT_TRUE(IsLoopbackAddress("localhost:50051"));
  EXPECT_TRUE(IsLoopbackAddress("[::1]:50051"));
  EXPECT_TRUE(IsLoopbackAddress("unix:/run/gyro.sock"));
  EXPECT_FALSE(IsLoopbackAddress("0.0.0.0:50051"));
  EXPECT_FALSE(IsLoopbackAddress("[::]:50051"));
  EXPECT_FALSE(IsLoopbackAddress("10.1.2.3:50051"));
  EXPECT_FALSE(IsLoopbackAddress("127example.com:1"));
}

TEST(ServerOptionsTest, CrossFieldChecks) {
  ServerOptions o;
  o.tls_cert_path = "cert.pem";
  EXPECT_THAT(ValidateServerOptions(o), StatusIs(absl::StatusCode::kInvalidArgument));
  o.tls_key_path = "key.pem";
  EXPECT_THAT(ValidateServerOptions(o), IsOk());
  ServerOptions ca;
  ca.tls_client_ca_path = "ca.pem";
  EXPECT_THAT(ValidateServerOptions(ca), StatusIs(absl::StatusCode::kInvalidArgument));
  ServerOptions limits;
  limits.engine.limits.max_batch_samples = 0;
  EXPECT_THAT(ValidateServerOptions(limits), StatusIs(absl::StatusCode::kInvalidArgument));
}

}  // namespace
}  // namespace gyrocomp
