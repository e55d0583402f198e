#ifndef GYROCOMP_BENCH_LOADGEN_SIM_DATA_H_
#define GYROCOMP_BENCH_LOADGEN_SIM_DATA_H_

#include <grpcpp/grpcpp.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/data/record.h"
#include "gyrocomp/v1/samples.pb.h"

namespace gyrocomp::loadgen {

// Simulated bench records (sim/) the load generator sends, made once before
// the clock starts.
//
// Thread-safe after Make (read-only).
class SimData {
 public:
  // `count` start-up records of `serial`, `duration_s` long each, seeds
  // seed, seed+1, ...
  static SimData Make(const std::string& serial, int count, double duration_s, std::uint64_t seed);

  const std::vector<Record>& records() const { return records_; }

  // Samples first .. first+n-1 of an endless stream made by repeating the
  // first record's bias and intensity, with t_s continuing at its sample
  // period so time always increases; record index 0.
  void FillBatch(std::int64_t first, int n, v1::SampleBatch* batch) const;

  // The records as wire batches of at most batch_samples.
  std::vector<v1::SampleBatch> Batches(int batch_samples) const;

 private:
  std::vector<Record> records_;
  double sample_period_s_ = 1.0;
};

// "OK", "UNAVAILABLE", ...
std::string StatusCodeName(grpc::StatusCode code);

}  // namespace gyrocomp::loadgen

#endif  // GYROCOMP_BENCH_LOADGEN_SIM_DATA_H_
