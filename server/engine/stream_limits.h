#ifndef GYROCOMP_SERVER_ENGINE_STREAM_LIMITS_H_
#define GYROCOMP_SERVER_ENGINE_STREAM_LIMITS_H_

#include <cstdint>

namespace gyrocomp {

// Per-call limits on streamed sample data. Exceeding one is
// RESOURCE_EXHAUSTED naming the limit.
struct StreamLimits {
  // Samples in one batch message.
  std::int64_t max_batch_samples = 100000;
  // Records in one call (Train / Evaluate; Compensate too).
  std::int64_t max_records = 1000;
  // Samples in one call, all records together. Compensate streams are
  // long-lived, so this applies to Train and Evaluate only.
  std::int64_t max_samples = 20000000;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_STREAM_LIMITS_H_
