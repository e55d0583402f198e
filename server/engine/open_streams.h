#ifndef GYROCOMP_SERVER_ENGINE_OPEN_STREAMS_H_
#define GYROCOMP_SERVER_ENGINE_OPEN_STREAMS_H_

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "absl/time/time.h"

namespace gyrocomp {

// The Compensate streams open now, each with a decimated tap of its raw
// and compensated bias, its answers' flags and confidence, and its drift
// alarm state for the console's Live page.
//
// A stream's samples are gathered into bins of kBinS seconds of stream time
// (t_s; when a new record starts again at a smaller t_s the time axis is
// moved on, so it never goes back), each bin keeping the count, mean and
// sum of squared deviations of both biases. The last kBins bins are kept.
// Publish() is called once per batch: it takes the stream's own mutex once
// and allocates nothing; per sample it does a comparison and, per bias, two
// additions and a multiplication (sums of the deviations from the bin's
// first value, which keeps the variance exact to rounding without a
// division per sample).
//
// Thread-safe.
class OpenStreams {
 public:
  static constexpr double kBinS = 0.05;       // 20 bins per second of stream
  static constexpr std::size_t kBins = 1200;  // 60 s of stream

  struct Info {
    std::int64_t id = 0;  // unique for the server's life
    std::string serial;
    std::int64_t version = 0;
    std::string client;  // station / token name or peer address
    absl::Time opened_at;
    std::int64_t samples = 0;
    double samples_per_s = 0.0;  // since opened, wall clock
    bool alarmed = false;        // its drift alarm is raised now
  };

  struct Bin {
    double t_s = 0.0;  // start of the bin on the stream's time axis
    std::int64_t count = 0;
    double raw_mean_hz = 0.0;
    double raw_m2_hz2 = 0.0;  // Σ (x - mean)^2
    double compensated_mean_hz = 0.0;
    double compensated_m2_hz2 = 0.0;
    std::int64_t flagged = 0;  // samples whose flag word was not 0
    // Samples that carried a confidence, and the sum of their 1-sigma, Hz.
    std::int64_t sigma_count = 0;
    double sigma_sum_hz = 0.0;
  };

  class Stream {
   public:
    // The samples of one processed batch. REQUIRES: same lengths, except
    // drift_sigma_hz, which is empty for a model without confidence.
    void Publish(std::span<const double> t_s, std::span<const double> bias_hz,
                 std::span<const double> compensated_bias_hz, std::span<const std::uint32_t> flags,
                 std::span<const double> drift_sigma_hz);
    // The stream's drift alarm was raised (true) or cleared.
    void SetAlarmed(bool alarmed) { alarmed_.store(alarmed, std::memory_order_relaxed); }
    // The kept bins, oldest first (the newest may still be filling).
    std::vector<Bin> Bins() const;
    Info info() const;

   private:
    friend class OpenStreams;
    Stream(Info info) : info_(std::move(info)) {}

    // A bin being summed: deviations d = x - ref from the bin's first
    // values, Σd and Σd^2 (mean = ref + Σd/n, M2 = Σd^2 - (Σd)^2/n).
    struct Sums {
      double t_s = 0.0;
      std::int64_t count = 0;
      double raw_ref = 0.0, raw_sum = 0.0, raw_sum2 = 0.0;
      double comp_ref = 0.0, comp_sum = 0.0, comp_sum2 = 0.0;
      std::int64_t flagged = 0, sigma_count = 0;
      double sigma_sum = 0.0;
    };

    const Info info_;  // samples and samples_per_s are filled by info()
    std::atomic<std::int64_t> samples_{0};
    std::atomic<bool> alarmed_{false};
    mutable std::mutex mu_;
    std::vector<Sums> ring_ = std::vector<Sums>(kBins);  // guarded by mu_
    std::size_t next_ = 0;                               // slots used: min(filled_, kBins)
    std::size_t filled_ = 0;
    double last_t_s_ = 0.0;  // last sample's t_s as received
    double offset_s_ = 0.0;  // added to t_s so the axis never goes back
    bool started_ = false;
  };

  // Unregisters its stream when destroyed.
  class Handle {
   public:
    Handle() = default;
    Handle(Handle&& other) noexcept { *this = std::move(other); }
    Handle& operator=(Handle&& other) noexcept;
    ~Handle();
    Stream* get() const { return stream_.get(); }
    explicit operator bool() const { return stream_ != nullptr; }

   private:
    friend class OpenStreams;
    OpenStreams* owner_ = nullptr;
    std::shared_ptr<Stream> stream_;
  };

  // Registers a stream; it stays listed until the handle goes.
  Handle Open(std::string serial, std::int64_t version, std::string client);

  // Every open stream, oldest first.
  std::vector<Info> List() const;
  // The stream `id` while it is open (the pointer keeps its bins readable
  // after it closes); nullptr when there is none.
  std::shared_ptr<const Stream> Find(std::int64_t id) const;

 private:
  void Close(std::int64_t id);

  mutable std::mutex mu_;
  std::int64_t next_id_ = 1;
  std::map<std::int64_t, std::shared_ptr<Stream>> streams_;
};

// The rolling standard deviation (n - 1) of raw and compensated bias over
// `bins`, combined with Chan's parallel formula; 0 with fewer than two
// samples. Also the bins' flagged samples and confidence sums.
struct RollingStd {
  double raw_hz = 0.0;
  double compensated_hz = 0.0;
  std::int64_t samples = 0;
  std::int64_t flagged = 0;
  std::int64_t sigma_count = 0;
  double sigma_sum_hz = 0.0;
};
RollingStd CombineBins(std::span<const OpenStreams::Bin> bins);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_OPEN_STREAMS_H_
