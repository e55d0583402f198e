#include "tests/client/remote/cli_runner.h"

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/file_io.h"

extern char** environ;

namespace gyrocomp::testing {
namespace {

std::string Slurp(const std::string& path) { return ReadFile(path).value_or(""); }

std::string TempPath(const char* tag) {
  std::string pattern =
      (std::filesystem::temp_directory_path() / (std::string("gyrocomp-cli-") + tag + "-XXXXXX"))
          .string();
  const int fd = mkstemp(pattern.data());
  if (fd >= 0) close(fd);
  return pattern;
}

}  // namespace

std::string CliBinary() {
#ifdef GYROCOMP_CLI_PATH
  return GYROCOMP_CLI_PATH;
#else
  const char* env = std::getenv("GYROCOMP_CLI_PATH");
  return env != nullptr ? env : "";
#endif
}

CliProcess::CliProcess(const std::vector<std::string>& args, const Env& env)
    : out_path_(TempPath("out")), err_path_(TempPath("err")) {
  std::vector<std::string> argv_s = {CliBinary()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<std::string> env_s;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string kv = *e;
    if (kv.rfind("GYROCOMP_SERVER=", 0) == 0 || kv.rfind("GYROCOMP_TOKEN=", 0) == 0) continue;
    env_s.push_back(kv);
  }
  for (const auto& [k, v] : env) env_s.push_back(k + "=" + v);
  pid_ = fork();
  if (pid_ == 0) {
    std::freopen(out_path_.c_str(), "w", stdout);
    std::freopen(err_path_.c_str(), "w", stderr);
    std::vector<char*> argv, envp;
    for (std::string& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (std::string& e : env_s) envp.push_back(e.data());
    envp.push_back(nullptr);
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
}

CliProcess::~CliProcess() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  std::remove(out_path_.c_str());
  std::remove(err_path_.c_str());
}

void CliProcess::Signal(int signal_number) {
  if (pid_ > 0) kill(pid_, signal_number);
}

CliResult CliProcess::Wait() {
  CliResult r;
  int status = 0;
  if (pid_ > 0 && waitpid(pid_, &status, 0) == pid_) {
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  pid_ = -1;
  r.out = Slurp(out_path_);
  r.err = Slurp(err_path_);
  return r;
}

CliResult RunCli(const std::vector<std::string>& args, const Env& env) {
  CliProcess p(args, env);
  return p.Wait();
}

}  // namespace gyrocomp::testing
