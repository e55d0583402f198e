#ifndef GYROCOMP_BENCH_RPC_STREAM_LOAD_H_
#define GYROCOMP_BENCH_RPC_STREAM_LOAD_H_

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <semaphore>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "gyrocomp/v1/compensation.grpc.pb.h"

namespace gyrocomp::bench {

// What one load stream sends.
struct StreamLoadOptions {
  std::string serial = "BENCH-00000";  // gyro whose "production" model serves
  int batch_samples = 1000;            // samples per SampleBatch, >= 1
  // Batches in flight (written, not yet answered): 1 = lock step, so the
  // recorded latency is the bare round trip; more keeps the pipe full.
  int window = 4;
};

// One Compensate stream driven at full speed: a writer thread sends
// batches of smooth synthetic samples (t_s keeps increasing, so the stream
// is one endless record) while a reader thread takes the answers, checks
// their length and counts samples. Round-trip times (write start to
// answer) are recorded while recording is on.
//
// Thread safety: the accessors may be called from any thread while the
// stream runs; Stop() once, from one thread.
class StreamLoad {
 public:
  // Opens the stream (header, StreamOpened) and starts both threads. The
  // server's status when it refuses the stream.
  static absl::StatusOr<std::unique_ptr<StreamLoad>> Start(std::shared_ptr<grpc::Channel> channel,
                                                           const StreamLoadOptions& options);
  ~StreamLoad();

  std::int64_t samples_answered() const { return samples_answered_.load(); }
  void set_recording(bool on) { recording_.store(on); }
  // Stops writing, drains the answers, finishes the call and returns its
  // status (OK, or the first problem seen: a server error or a wrong-length
  // answer).
  absl::Status Stop();
  // Round trips recorded while recording was on, in seconds. After Stop().
  const std::vector<double>& round_trips_s() const { return round_trips_s_; }

 private:
  using Clock = std::chrono::steady_clock;
  StreamLoad(const StreamLoadOptions& options, std::unique_ptr<grpc::ClientContext> context,
             std::unique_ptr<v1::Compensation::Stub> stub);
  void WriteLoop();
  void ReadLoop();

  const StreamLoadOptions options_;
  std::unique_ptr<grpc::ClientContext> context_;
  std::unique_ptr<v1::Compensation::Stub> stub_;
  std::unique_ptr<grpc::ClientReaderWriter<v1::CompensateRequest, v1::CompensateResponse>> rw_;
  std::counting_semaphore<1 << 20> slots_;
  std::mutex sent_mu_;
  std::deque<Clock::time_point> sent_at_;  // write times of unanswered batches
  std::atomic<bool> stop_{false};
  std::atomic<bool> recording_{false};
  std::atomic<std::int64_t> samples_answered_{0};
  std::vector<double> round_trips_s_;  // reader thread only until Stop()
  absl::Status reader_status_;         // reader thread only until Stop()
  std::thread writer_;
  std::thread reader_;
};

}  // namespace gyrocomp::bench

#endif  // GYROCOMP_BENCH_RPC_STREAM_LOAD_H_
