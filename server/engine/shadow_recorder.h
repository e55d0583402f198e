#ifndef GYROCOMP_SERVER_ENGINE_SHADOW_RECORDER_H_
#define GYROCOMP_SERVER_ENGINE_SHADOW_RECORDER_H_

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "registry/model_registry.h"
#include "server/engine/background_writer.h"

namespace gyrocomp {

// Carries the shadow comparisons of Compensate streams to the registry off
// the streams' threads: Add() merges a stream's delta into an in-memory
// map (a short lock, no I/O), and one writer thread adds the merged sums to
// the registry (ModelRegistry::AddShadowComparison) every `interval` and
// whenever Flush() asks. A failed write keeps its sums for the next round.
// List() reads the registry after a Flush(), so a caller sees every delta
// added before it (and what other replicas wrote).
//
// Thread-safe.
class ShadowRecorder {
 public:
  // REQUIRES: registry outlives this; interval > 0.
  ShadowRecorder(ModelRegistry* registry, absl::Duration interval);
  // Writes what is pending (one attempt), then stops the writer.
  ~ShadowRecorder() = default;
  ShadowRecorder(const ShadowRecorder&) = delete;
  ShadowRecorder& operator=(const ShadowRecorder&) = delete;

  // Queues `delta` (its serial and versions name the comparison; its
  // sample_period_s is kept from the first delta of a key). Does not wait
  // for the registry.
  void Add(const ShadowComparison& delta);

  // Waits until every delta added before the call has been offered to the
  // registry; returns the first error of that round (those sums stay
  // queued for the next one).
  absl::Status Flush();

  // Flush(), then the gyro's stored comparisons (ModelRegistry::
  // ListShadowComparisons: NOT_FOUND for an unknown serial). A flush error
  // is returned as is.
  absl::StatusOr<std::vector<ShadowComparison>> List(const std::string& serial);

 private:
  using Key = std::tuple<std::string, std::int64_t, std::int64_t>;
  // Writes `batch`, re-queueing what fails; returns the first error.
  absl::Status Write(std::map<Key, ShadowComparison>& batch);
  // One writer round: takes what is pending and writes it.
  absl::Status Round();

  ModelRegistry* const registry_;
  std::mutex mu_;
  std::map<Key, ShadowComparison> pending_;
  BackgroundWriter writer_;  // last: stops before pending_ goes
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_SHADOW_RECORDER_H_
