#ifndef GYROCOMP_CLIENT_COMPENSATE_STREAM_H_
#define GYROCOMP_CLIENT_COMPENSATE_STREAM_H_

#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "local/sample_batch.h"

namespace gyrocomp {

// Which model serves a Compensate stream (gyrocomp.v1.StreamOpened). The
// stream stays on this version for its whole life, even if an alias moves.
struct CompensateStreamInfo {
  std::string serial;
  std::int64_t version = 0;
  std::string resolved_from;  // e.g. "alias production", "version 3"
  std::string recipe;
  double sample_period_s = 0.0;  // the model's sample period after preprocessing
  // The gyro's scale factor, Hz of beat frequency per deg/h; 0 when the
  // registry has none.
  double scale_factor_hz_per_deg_per_h = 0.0;
  // The model gives a confidence: every batch carries drift_sigma_hz.
  bool has_confidence = false;
  // The shadow version compared on the server (0: no shadow) and how its
  // selector resolved ("alias candidate").
  std::int64_t shadow_version = 0;
  std::string shadow_resolved_from;
};

// An open Compensate stream to gyrocomp-server (Client::OpenCompensateStream):
// write sample batches, read one compensated batch per written batch, in
// order. Meant for live benches and navigation software that stream for
// hours; the channel's keepalive notices a dead peer.
//
// Two ways to drive it:
//  - lock-step: Process(batch) writes one batch and waits for its answer;
//  - pipelined: one thread calls Write() while another calls Read(); the
//    server answers in order, so the k-th Read() answers the k-th Write().
// Then call Finish() (or just destroy the stream, which cancels it).
//
// Thread safety: Write()/WritesDone() from one thread and Read() from
// another may run concurrently; Process(), Finish() and Cancel() only while
// no other call on the stream runs (Cancel() may run from any thread).
class CompensateStream {
 public:
  ~CompensateStream();  // cancels the call if Finish() was not called
  CompensateStream(const CompensateStream&) = delete;
  CompensateStream& operator=(const CompensateStream&) = delete;

  const CompensateStreamInfo& info() const { return info_; }

  // Hands one batch to gRPC (blocks while flow control holds it back).
  // ABORTED when the stream is already closed (the server rejected an
  // earlier batch, or the connection broke): Read() or Finish() then returns
  // the real status, e.g. INVALID_ARGUMENT "record 0, sample 118: bias_hz
  // is NaN". FAILED_PRECONDITION after WritesDone().
  absl::Status Write(const SampleBatch& batch);
  // Tells the server no more batches follow.
  absl::Status WritesDone();

  // The answer to the oldest unanswered batch. OUT_OF_RANGE when the
  // server ended the stream cleanly (after WritesDone and all answers);
  // otherwise the server's error status (as Finish()).
  absl::StatusOr<CompensatedBatch> Read();

  // Write(batch) then Read(); on failure the server's status.
  absl::StatusOr<CompensatedBatch> Process(const SampleBatch& batch);

  // Half-closes if needed, discards answers not read yet and returns the
  // call's final status: OK, or the server's error.
  absl::Status Finish();

  // Cancels the call; pending and later calls fail with CANCELLED.
  void Cancel();

  // The gRPC call behind the stream (client/compensate_call.h); internal.
  struct Call;

 private:
  friend class Client;
  CompensateStream(std::unique_ptr<Call> call, CompensateStreamInfo info);

  std::unique_ptr<Call> call_;
  CompensateStreamInfo info_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CLIENT_COMPENSATE_STREAM_H_
