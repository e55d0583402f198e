#ifndef GYROCOMP_TESTS_CLIENT_REMOTE_CLI_RUNNER_H_
#define GYROCOMP_TESTS_CLIENT_REMOTE_CLI_RUNNER_H_

// Runs the gyrocomp CLI under test as a subprocess.

#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace gyrocomp::testing {

// Path of the gyrocomp CLI under test (GYROCOMP_CLI_PATH).
std::string CliBinary();

struct CliResult {
  int exit_code = -1;  // 128 + signal when killed by one
  std::string out;     // stdout
  std::string err;     // stderr
};

// Extra environment for the child; GYROCOMP_SERVER and GYROCOMP_TOKEN are
// removed from the inherited environment unless given here.
using Env = std::map<std::string, std::string>;

// Runs `gyrocomp args...` to completion.
CliResult RunCli(const std::vector<std::string>& args, const Env& env = {});

// A gyrocomp CLI running in the background.
class CliProcess {
 public:
  CliProcess(const std::vector<std::string>& args, const Env& env = {});
  ~CliProcess();  // kills it if still running
  void Signal(int signal_number);
  // Waits for the exit and collects its output.
  CliResult Wait();

 private:
  pid_t pid_ = -1;
  std::string out_path_;
  std::string err_path_;
};

}  // namespace gyrocomp::testing

#endif  // GYROCOMP_TESTS_CLIENT_REMOTE_CLI_RUNNER_H_
