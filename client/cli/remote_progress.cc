#include "client/cli/remote_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace gyrocomp::cli {

std::string ProgressBar(double done, double total, int width) {
  const double fraction = total > 0.0 ? std::clamp(done / total, 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(std::floor(fraction * width));
  return absl::StrFormat("[%s%s] %3d%%", std::string(static_cast<std::size_t>(filled), '#'),
                         std::string(static_cast<std::size_t>(width - filled), '.'),
                         static_cast<int>(std::floor(fraction * 100.0)));
}

TrainProgressDisplay::TrainProgressDisplay() : terminal_(isatty(STDERR_FILENO) == 1) {}

void TrainProgressDisplay::PhaseLine(const std::string& phase, const std::string& text) {
  if (terminal_ || phase == last_phase_) return;
  last_phase_ = phase;
  std::cerr << "gyrocomp: " << text << '\n';
}

void TrainProgressDisplay::Upload(const UploadProgress& p) {
  const std::string text = absl::StrFormat(
      "uploading %s record %d/%d, %d of %d samples",
      ProgressBar(static_cast<double>(p.samples_sent), static_cast<double>(p.total_samples)),
      p.records_sent, p.total_records, p.samples_sent, p.total_samples);
  line_.Update(text);
  if (p.done) {
    PhaseLine("upload", absl::StrFormat("uploaded %d samples in %d records", p.total_samples,
                                        p.total_records));
  }
}

void TrainProgressDisplay::Training(const TrainProgress& p) {
  std::string text = absl::StrFormat("training %-10s member %d  epoch %5d  rmse %.3e Hz", p.phase,
                                     p.restart, p.epoch, p.train_rmse_hz);
  if (p.validation_rmse_hz > 0.0)
    absl::StrAppendFormat(&text, "  val %.3e Hz", p.validation_rmse_hz);
  absl::StrAppendFormat(&text, "  %.1f s", p.elapsed_s);
  line_.Update(text);
  PhaseLine(p.phase, absl::StrCat("server: ", p.phase));
}

}  // namespace gyrocomp::cli
