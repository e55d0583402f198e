#ifndef GYROCOMP_SERVER_RPC_TRAIN_REACTOR_H_
#define GYROCOMP_SERVER_RPC_TRAIN_REACTOR_H_

#include <grpcpp/alarm.h>
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <memory>
#include <mutex>

#include "gyrocomp/v1/compensation.pb.h"
#include "server/engine/record_assembler.h"
#include "server/engine/training_job.h"
#include "server/rpc/auth.h"
#include "server/rpc/service_context.h"

namespace gyrocomp {

// One Train call. Reads the spec and the records, hands them to the engine's
// worker pool, then polls the job on a timer (grpc::Alarm) and streams
// progress until the job ends, then the result (or the job's error).
//
// A cancelled or broken call cancels the job; the job then stores nothing.
// Deletes itself once gRPC is done with it and no timer is pending.
class TrainReactor : public grpc::ServerBidiReactor<v1::TrainRequest, v1::TrainResponse> {
 public:
  TrainReactor(grpc::CallbackServerContext* context, const ServiceContext& services);

  void OnReadDone(bool ok) override;
  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override;

 private:
  absl::Status HandleRequest();
  absl::Status StartJob();
  void ArmTimerLocked();
  void OnTimer(bool ok);
  void PumpLocked();
  void FinishLocked(const absl::Status& status);

  grpc::CallbackServerContext* const context_;
  const ServiceContext services_;
  ServerMetrics::OpenStream open_stream_;
  Caller caller_;

  // Read phase: touched only from OnReadDone (one read at a time).
  v1::TrainRequest request_;
  bool have_spec_ = false;
  TrainingSpec spec_;
  RecordAssembler assembler_;

  std::mutex mu_;
  std::shared_ptr<TrainingJob> job_;
  std::unique_ptr<grpc::Alarm> alarm_;
  v1::TrainResponse response_;
  std::chrono::steady_clock::time_point last_progress_;
  bool timer_pending_ = false;
  bool write_in_flight_ = false;
  bool finished_ = false;  // Finish() called
  bool done_ = false;      // OnDone() called
  bool cancelled_ = false;
  ClientStreamQuota::Slot slot_;  // released when the call finishes
};

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_RPC_TRAIN_REACTOR_H_
