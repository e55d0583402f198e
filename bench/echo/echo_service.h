#ifndef GYROCOMP_BENCH_ECHO_ECHO_SERVICE_H_
#define GYROCOMP_BENCH_ECHO_ECHO_SERVICE_H_

#include <grpcpp/grpcpp.h>

#include "gyrocomp/v1/compensation.grpc.pb.h"

namespace gyrocomp::bench {

// The gRPC floor for Compensate: a gyrocomp.v1.Compensation service whose
// Compensate answers the same messages as gyrocomp-server's, built the same
// way (callback API, one reactor per stream, lock-step read -> answer ->
// write, one reused response message), but does no work: the header gets a
// fixed StreamOpened, every batch gets a CompensatedBatch of the same length
// with t_s copied, compensated_bias_hz = bias_hz and predicted_drift_hz = 0.
// So the bytes on the wire equal gyrocomp's and the difference between the
// two servers' throughput is what gyrocomp's service adds. Train and
// Evaluate are not implemented (UNIMPLEMENTED).
//
// Thread-safe (gRPC's threads call it; every stream has its own reactor).
class EchoCompensationService final : public v1::Compensation::CallbackService {
 public:
  grpc::ServerBidiReactor<v1::CompensateRequest, v1::CompensateResponse>* Compensate(
      grpc::CallbackServerContext* context) override;
};

}  // namespace gyrocomp::bench

#endif  // GYROCOMP_BENCH_ECHO_ECHO_SERVICE_H_
