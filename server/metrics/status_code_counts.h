#ifndef GYROCOMP_SERVER_METRICS_STATUS_CODE_COUNTS_H_
#define GYROCOMP_SERVER_METRICS_STATUS_CODE_COUNTS_H_

#include <array>
#include <atomic>
#include <cstdint>

#include "absl/status/status.h"

namespace gyrocomp {

// One counter per canonical status code (OK .. UNAUTHENTICATED, the same
// numbers as gRPC's codes). Add() is one relaxed atomic add.
//
// Thread-safe.
class StatusCodeCounts {
 public:
  static constexpr int kNumCodes = 17;

  // Codes outside 0..16 count as UNKNOWN.
  void Add(int code) {
    if (code < 0 || code >= kNumCodes) code = static_cast<int>(absl::StatusCode::kUnknown);
    counts_[static_cast<std::size_t>(code)].fetch_add(1, std::memory_order_relaxed);
  }
  std::uint64_t count(int code) const {
    return counts_[static_cast<std::size_t>(code)].load(std::memory_order_relaxed);
  }

 private:
  std::array<std::atomic<std::uint64_t>, kNumCodes> counts_{};
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_METRICS_STATUS_CODE_COUNTS_H_
