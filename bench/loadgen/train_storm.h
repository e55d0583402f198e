#ifndef GYROCOMP_BENCH_LOADGEN_TRAIN_STORM_H_
#define GYROCOMP_BENCH_LOADGEN_TRAIN_STORM_H_

#include <cstdint>
#include <map>
#include <string>

#include "bench/loadgen/latency_summary.h"
#include "bench/loadgen/load_options.h"

namespace gyrocomp::loadgen {

struct TrainStormReport {
  int trainings = 0;
  int stored = 0;   // finished OK with a version
  int refused = 0;  // RESOURCE_EXHAUSTED: the training queue was full
  double elapsed_s = 0.0;
  double trainings_per_s = 0.0;               // stored ones
  LatencySummary call_latency;                // whole Train call, stored ones
  std::map<std::string, int> errors_by_code;  // other failures
  std::int64_t errors() const;
};

// options.trainings Train calls on options.serial with options.recipe,
// at most options.concurrency at a time, each sending options.records
// simulated records; a storm against the server's bounded queue. Stops
// starting new calls after options.duration_s.
TrainStormReport RunTrainStorm(const LoadOptions& options);

// One training of options.serial with the "linear" recipe on simulated
// data, stored as its production version, so a Compensate load has a
// model. The call's status.
grpc::Status TrainOnce(const LoadOptions& options);

}  // namespace gyrocomp::loadgen

#endif  // GYROCOMP_BENCH_LOADGEN_TRAIN_STORM_H_
