#ifndef GYROCOMP_BENCH_LOADGEN_COMPENSATE_LOAD_H_
#define GYROCOMP_BENCH_LOADGEN_COMPENSATE_LOAD_H_

#include <cstdint>
#include <map>
#include <string>

#include "bench/loadgen/latency_summary.h"
#include "bench/loadgen/load_options.h"

namespace gyrocomp::loadgen {

struct CompensateReport {
  int streams = 0;
  std::int64_t batches = 0;
  std::int64_t samples = 0;
  double elapsed_s = 0.0;
  double samples_per_s = 0.0;
  LatencySummary batch_latency;  // write of a batch to its answer
  // Streams that ended with an error, by status code name, and answers
  // whose length or timestamps did not match what was sent.
  std::map<std::string, int> errors_by_code;
  // The first failed stream's status message for each code, for diagnosis.
  std::map<std::string, std::string> first_error_message;
  std::int64_t mismatched_batches = 0;
  std::int64_t errors() const;
};

// Opens options.streams Compensate streams at once (spread over
// options.channels connections) on options.serial's default model, and
// has each send batches of options.batch_samples simulated samples, one at
// a time, reading each answer before the next, until options.duration_s
// (or max_batches) is reached; then half-closes and waits for the status.
CompensateReport RunCompensateLoad(const LoadOptions& options);

}  // namespace gyrocomp::loadgen

#endif  // GYROCOMP_BENCH_LOADGEN_COMPENSATE_LOAD_H_
