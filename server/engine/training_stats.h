#ifndef GYROCOMP_SERVER_ENGINE_TRAINING_STATS_H_
#define GYROCOMP_SERVER_ENGINE_TRAINING_STATS_H_

#include "absl/status/status.h"
#include "server/metrics/histogram.h"
#include "server/metrics/status_code_counts.h"

namespace gyrocomp {

// What finished trainings did: how long each took from queueing to its end
// (seconds) and how each ended (OK, CANCELLED, INVALID_ARGUMENT, the
// registry's error, ...). Filled by the engine's workers, read by the
// metrics endpoint.
//
// Thread-safe.
struct TrainingStats {
  Histogram duration_s{Histogram::DurationBoundsS()};
  StatusCodeCounts outcomes;

  void Record(const absl::Status& status, double elapsed_s) {
    duration_s.Observe(elapsed_s);
    outcomes.Add(static_cast<int>(status.code()));
  }
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_TRAINING_STATS_H_
