#include "core/live/live_compensator.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/data/features.h"
#include "core/live/sample_flags.h"

namespace gyrocomp {
namespace {

std::uint32_t DecisionFlags(SpikeGuard::Decision decision) {
  using D = SpikeGuard::Decision;
  switch (decision) {
    case D::kNone:
      return 0;
    case D::kHeld:
      return sample_flags::kIntensityHeld;
    case D::kGlitch:
      return sample_flags::kGlitchBridged;
    case D::kEvent:
      return sample_flags::kEventAccepted;
    case D::kStuckHeld:
      return sample_flags::kStuck | sample_flags::kIntensityHeld;
    case D::kStuckBridged:
      return sample_flags::kStuckBridged;
    case D::kStuck:
      return sample_flags::kStuck;
  }
  return 0;
}

}  // namespace

LiveCompensator::LiveCompensator(std::shared_ptr<const Model> model, const LiveOptions& options)
    : model_(std::move(model)),
      options_(options),
      compensator_(model_, options.evaluation),
      guard_(options.intensity),
      max_gap_samples_(options.max_bridged_gap_s / model_->sample_period_s) {}

void LiveCompensator::StartRecord() {
  compensator_.StartRecord();
  guard_.Reset();
  counts_ = {};
  samples_ = 0;
  last_t_s_ = 0.0;
  if (log_ != nullptr) *log_ = {};
}

LiveCounts LiveCompensator::record_counts() const {
  LiveCounts c = counts_;
  c.glitch_samples += guard_.glitch_samples();
  c.stuck_samples += guard_.stuck_samples();
  return c;
}

void LiveCompensator::AdvanceDecided(std::size_t count) {
  if (log_ != nullptr) {
    log_->decided_intensity_v.insert(log_->decided_intensity_v.end(), decided_.begin(),
                                     decided_.begin() + static_cast<std::ptrdiff_t>(count));
  }
  StreamingCompensator::Trace trace;
  trace.untracked = std::span<std::uint8_t>(untracked_after_.data(), count);
  if (model_->has_confidence()) trace.spread_hz = std::span<double>(spread_after_.data(), count);
  compensator_.AdvanceBatch(std::span<const double>(decided_.data(), count),
                            std::span<double>(drift_after_.data(), count), trace);
}

std::uint32_t LiveCompensator::HandleGap(double t_s, double intensity_v, bool* accepted) {
  const double period = model_->sample_period_s;
  const double missing = std::round((t_s - last_t_s_) / period) - 1.0;
  // A held run is as good as it gets: pass it on as measured.
  AdvanceDecided(static_cast<std::size_t>(guard_.Flush(decided_.data())));
  if (missing > max_gap_samples_) {
    counts_.glitch_samples += guard_.glitch_samples();
    counts_.stuck_samples += guard_.stuck_samples();
    ++counts_.gap_resets;
    compensator_.RestartFeatures();
    if (log_ != nullptr) {
      log_->feature_restarts.push_back(static_cast<std::int64_t>(log_->decided_intensity_v.size()));
    }
    guard_.Reset();
    *accepted = false;
    return sample_flags::kGapReset;
  }
  // The missing samples' intensity on the straight line
  //   x_v = x_a + v / (m + 1) * (x - x_a),  v = 1 .. m,
  // x_a the last decided value: the drift steps they stand for are added.
  const auto m = static_cast<long>(missing);
  const double base = guard_.last_value();
  long v = 1;
  while (v <= m) {
    const std::size_t count =
        std::min<std::size_t>(decided_.size(), static_cast<std::size_t>(m - v + 1));
    for (std::size_t j = 0; j < count; ++j, ++v) {
      decided_[j] =
          base + static_cast<double>(v) / static_cast<double>(m + 1) * (intensity_v - base);
    }
    AdvanceDecided(count);
  }
  ++counts_.gaps;
  counts_.missing_samples += m;
  guard_.AcceptAfterGap(intensity_v, m);
  *accepted = true;
  return sample_flags::kGapBridged;
}

void LiveCompensator::StepBatch(std::span<const double> t_s, std::span<const double> bias_hz,
                                std::span<const double> intensity_v,
                                std::span<double> compensated_bias_hz,
                                std::span<double> predicted_drift_hz,
                                std::span<std::uint32_t> flags, std::span<double> drift_sigma_hz) {
  const std::size_t n = t_s.size();
  const double gap_s = options_.gap_factor * model_->sample_period_s;
  const std::int64_t warm_up =
      std::max<std::int64_t>(kFirstFeatureSample, options_.intensity.warm_up);
  const auto max_emit = static_cast<std::size_t>(guard_.max_emit());
  const Normaliser& norm = model_->normaliser;
  const double margin = options_.intensity_range_margin;
  const double sigma_scale = model_->has_confidence() ? model_->confidence_scale : 0.0;
  std::size_t i = 0;
  while (i < n) {
    std::size_t count = 0;  // decided values this pass
    std::size_t k = 0;      // raw samples this pass
    double drift_before = compensator_.drift_hz();
    bool untracked_before = compensator_.mode_untracked();
    double spread_before = compensator_.drift_spread_hz();
    while (i + k < n && k < kChunk && count + max_emit <= decided_.size()) {
      const std::size_t s = i + k;
      std::uint32_t f = 0;
      bool accepted = false;
      if (samples_ > 0 && options_.bridge_gaps && t_s[s] - last_t_s_ > gap_s) {
        if (k > 0) break;  // decide this pass first; the gap starts the next one
        f |= HandleGap(t_s[s], intensity_v[s], &accepted);
        drift_before = compensator_.drift_hz();
        untracked_before = compensator_.mode_untracked();
        spread_before = compensator_.drift_spread_hz();
        if (accepted) decided_[count++] = intensity_v[s];
      }
      if (!accepted) {
        SpikeGuard::Decision decision;
        count += static_cast<std::size_t>(
            guard_.Push(intensity_v[s], decided_.data() + count, &decision));
        f |= DecisionFlags(decision);
      }
      through_[k] = static_cast<std::uint32_t>(count);
      if (samples_ < warm_up) f |= sample_flags::kWarmUp;
      const double level = norm.NormaliseIntensity(intensity_v[s]);
      if (level < -margin || level > 1.0 + margin) f |= sample_flags::kIntensityOutOfRange;
      if (!flags.empty()) flags[s] = f;
      last_t_s_ = t_s[s];
      ++samples_;
      ++k;
    }
    const std::int64_t logged_before =
        log_ != nullptr ? static_cast<std::int64_t>(log_->decided_intensity_v.size()) : 0;
    AdvanceDecided(count);
    // Sample j is answered with the drift (and mode) after the values
    // decided through it (those before this pass if none yet).
    for (std::size_t j = 0; j < k; ++j) {
      const bool decided = through_[j] > 0;
      const double d = decided ? drift_after_[through_[j] - 1] : drift_before;
      compensated_bias_hz[i + j] = bias_hz[i + j] - d;
      if (log_ != nullptr) log_->decided_through.push_back(logged_before + through_[j]);
      predicted_drift_hz[i + j] = d;
      const bool untracked = decided ? untracked_after_[through_[j] - 1] != 0 : untracked_before;
      if (untracked && !flags.empty()) flags[i + j] |= sample_flags::kModeUntracked;
      if (!drift_sigma_hz.empty()) {
        drift_sigma_hz[i + j] =
            sigma_scale * (decided ? spread_after_[through_[j] - 1] : spread_before);
      }
    }
    i += k;
  }
}

}  // namespace gyrocomp
