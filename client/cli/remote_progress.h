#ifndef GYROCOMP_CLIENT_CLI_REMOTE_PROGRESS_H_
#define GYROCOMP_CLIENT_CLI_REMOTE_PROGRESS_H_

#include <string>

#include "client/cli/progress.h"
#include "client/train_types.h"

namespace gyrocomp::cli {

// "[#########...........]  45%" for done/total (total > 0), `width` cells.
std::string ProgressBar(double done, double total, int width = 24);

// What `gyrocomp train` shows on stderr: an upload bar while records are
// sent, then the server's training progress (phase, member, epoch, RMSE).
// On a terminal one line is redrawn; otherwise one line per phase change,
// so logs show where a training went without a wall of redraws.
class TrainProgressDisplay {
 public:
  TrainProgressDisplay();
  void Upload(const UploadProgress& p);
  void Training(const TrainProgress& p);

 private:
  void PhaseLine(const std::string& phase, const std::string& text);

  bool terminal_;
  ProgressLine line_;
  std::string last_phase_;
};

}  // namespace gyrocomp::cli

#endif  // GYROCOMP_CLIENT_CLI_REMOTE_PROGRESS_H_
