#ifndef GYROCOMP_CLIENT_CLI_PROGRESS_H_
#define GYROCOMP_CLIENT_CLI_PROGRESS_H_

#include <chrono>
#include <string>

namespace gyrocomp::cli {

// A one-line progress display on stderr, redrawn at most 10 times a second
// and only when stderr is a terminal (logs stay clean when redirected).
class ProgressLine {
 public:
  ProgressLine();
  ~ProgressLine();  // clears the line
  void Update(const std::string& text);

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_PROGRESS_H_
