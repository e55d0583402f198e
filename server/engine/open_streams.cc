#include "server/engine/open_streams.h"

#include <algorithm>
#include <cmath>

#include "absl/time/clock.h"

namespace gyrocomp {

void OpenStreams::Stream::Publish(std::span<const double> t_s, std::span<const double> bias_hz,
                                  std::span<const double> compensated_bias_hz,
                                  std::span<const std::uint32_t> flags,
                                  std::span<const double> drift_sigma_hz) {
  const bool has_sigma = !drift_sigma_hz.empty();
  if (t_s.empty()) return;
  std::lock_guard<std::mutex> lock(mu_);
  Sums* bin = filled_ == 0 ? nullptr : &ring_[(next_ + kBins - 1) % kBins];
  double bin_end_s = bin == nullptr ? 0.0 : bin->t_s + kBinS;
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (started_ && t_s[i] < last_t_s_) offset_s_ += last_t_s_ - t_s[i] + kBinS;
    started_ = true;
    last_t_s_ = t_s[i];
    const double t = t_s[i] + offset_s_;
    if (bin == nullptr || t >= bin_end_s) {
      bin = &ring_[next_];
      *bin = Sums{.t_s = std::floor(t / kBinS) * kBinS,
                  .raw_ref = bias_hz[i],
                  .comp_ref = compensated_bias_hz[i]};
      bin_end_s = bin->t_s + kBinS;
      next_ = (next_ + 1) % kBins;
      filled_ = std::min(filled_ + 1, kBins);
    }
    ++bin->count;
    const double dr = bias_hz[i] - bin->raw_ref;
    bin->raw_sum += dr;
    bin->raw_sum2 += dr * dr;
    const double dc = compensated_bias_hz[i] - bin->comp_ref;
    bin->comp_sum += dc;
    bin->comp_sum2 += dc * dc;
    bin->flagged += flags[i] != 0 ? 1 : 0;
    if (has_sigma) {
      ++bin->sigma_count;
      bin->sigma_sum += drift_sigma_hz[i];
    }
  }
  samples_.fetch_add(static_cast<std::int64_t>(t_s.size()), std::memory_order_relaxed);
}

std::vector<OpenStreams::Bin> OpenStreams::Stream::Bins() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<Bin> out;
  out.reserve(filled_);
  const std::size_t first = (next_ + kBins - filled_) % kBins;
  for (std::size_t i = 0; i < filled_; ++i) {
    const Sums& s = ring_[(first + i) % kBins];
    const double n = static_cast<double>(s.count);
    out.push_back(
        Bin{.t_s = s.t_s,
            .count = s.count,
            .raw_mean_hz = s.raw_ref + s.raw_sum / n,
            .raw_m2_hz2 = std::max(0.0, s.raw_sum2 - s.raw_sum * s.raw_sum / n),
            .compensated_mean_hz = s.comp_ref + s.comp_sum / n,
            .compensated_m2_hz2 = std::max(0.0, s.comp_sum2 - s.comp_sum * s.comp_sum / n),
            .flagged = s.flagged,
            .sigma_count = s.sigma_count,
            .sigma_sum_hz = s.sigma_sum});
  }
  return out;
}

OpenStreams::Info OpenStreams::Stream::info() const {
  Info out = info_;
  out.samples = samples_.load(std::memory_order_relaxed);
  out.alarmed = alarmed_.load(std::memory_order_relaxed);
  const double elapsed_s = absl::ToDoubleSeconds(absl::Now() - info_.opened_at);
  out.samples_per_s = elapsed_s > 0 ? static_cast<double>(out.samples) / elapsed_s : 0.0;
  return out;
}

OpenStreams::Handle& OpenStreams::Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    if (owner_ != nullptr && stream_ != nullptr) owner_->Close(stream_->info_.id);
    owner_ = other.owner_;
    stream_ = std::move(other.stream_);
    other.owner_ = nullptr;
  }
  return *this;
}

OpenStreams::Handle::~Handle() {
  if (owner_ != nullptr && stream_ != nullptr) owner_->Close(stream_->info_.id);
}

OpenStreams::Handle OpenStreams::Open(std::string serial, std::int64_t version,
                                      std::string client) {
  Handle handle;
  std::lock_guard<std::mutex> lock(mu_);
  Info info{.id = next_id_++,
            .serial = std::move(serial),
            .version = version,
            .client = std::move(client),
            .opened_at = absl::Now()};
  handle.stream_ = std::shared_ptr<Stream>(new Stream(std::move(info)));
  handle.owner_ = this;
  streams_.emplace(handle.stream_->info_.id, handle.stream_);
  return handle;
}

std::vector<OpenStreams::Info> OpenStreams::List() const {
  std::vector<std::shared_ptr<Stream>> open;
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (const auto& [id, stream] : streams_) open.push_back(stream);
  }
  std::vector<Info> out;
  out.reserve(open.size());
  for (const auto& stream : open) out.push_back(stream->info());
  return out;
}

std::shared_ptr<const OpenStreams::Stream> OpenStreams::Find(std::int64_t id) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = streams_.find(id);
  return it == streams_.end() ? nullptr : it->second;
}

void OpenStreams::Close(std::int64_t id) {
  std::lock_guard<std::mutex> lock(mu_);
  streams_.erase(id);
}

RollingStd CombineBins(std::span<const OpenStreams::Bin> bins) {
  // Chan et al.: merging (n_a, mean_a, M2_a) with (n_b, mean_b, M2_b),
  //   d = mean_b - mean_a, n = n_a + n_b,
  //   mean = mean_a + d n_b / n,  M2 = M2_a + M2_b + d^2 n_a n_b / n.
  double n = 0, raw_mean = 0, raw_m2 = 0, comp_mean = 0, comp_m2 = 0;
  for (const OpenStreams::Bin& b : bins) {
    if (b.count == 0) continue;
    const double nb = static_cast<double>(b.count);
    const double total = n + nb;
    const double dr = b.raw_mean_hz - raw_mean;
    raw_mean += dr * nb / total;
    raw_m2 += b.raw_m2_hz2 + dr * dr * n * nb / total;
    const double dc = b.compensated_mean_hz - comp_mean;
    comp_mean += dc * nb / total;
    comp_m2 += b.compensated_m2_hz2 + dc * dc * n * nb / total;
    n = total;
  }
  RollingStd out;
  out.samples = static_cast<std::int64_t>(n);
  for (const OpenStreams::Bin& b : bins) {
    out.flagged += b.flagged;
    out.sigma_count += b.sigma_count;
    out.sigma_sum_hz += b.sigma_sum_hz;
  }
  if (n >= 2) {
    out.raw_hz = std::sqrt(raw_m2 / (n - 1));
    out.compensated_hz = std::sqrt(comp_m2 / (n - 1));
  }
  return out;
}

}  // namespace gyrocomp
