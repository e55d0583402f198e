#include "core/live/drift_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/live/live_score.h"
#include "core/live/sample_flags.h"

namespace gyrocomp {
namespace {

// Samples where the model answers outside what it was trained on: the flags
// already say not to trust them, so they are no evidence against the model.
constexpr std::uint32_t kUntrusted =
    sample_flags::kIntensityOutOfRange | sample_flags::kModeUntracked;

}  // namespace

DriftMonitor::DriftMonitor(double sample_period_s, const DriftMonitorOptions& options)
    : options_(options),
      block_samples_(std::max(1L, std::lround(options.block_s / sample_period_s))),
      guard_(ScoringGuardOptions()),
      decided_(static_cast<std::size_t>(guard_.max_emit())),
      diffs_(static_cast<std::size_t>(options.window_blocks)),
      diff_start_t_s_(static_cast<std::size_t>(options.window_blocks)),
      scratch_(static_cast<std::size_t>(options.window_blocks)) {}

void DriftMonitor::StartRecord() { BreakChain(); }

void DriftMonitor::BreakChain() {
  guard_.Reset();
  pending_ = 0;
  n_ = 0;
  sum_c_ = 0.0;
  sum_p_ = 0.0;
  have_prev_ = false;
}

std::optional<DriftAlarmEvent> DriftMonitor::Add(double t_s, double compensated_bias_hz,
                                                 double predicted_drift_hz, std::uint32_t flags) {
  t_s_ = t_s;
  if ((flags & kUntrusted) != 0) {
    BreakChain();
    return std::nullopt;
  }
  if ((flags & (sample_flags::kGapBridged | sample_flags::kGapReset)) != 0) BreakChain();
  if ((flags & sample_flags::kIntensityHeld) != 0) return std::nullopt;
  if (pending_ == static_cast<int>(pending_p_.size())) {
    // Cannot happen with max_hold <= kMaxHoldLimit; keep the FIFO bounded.
    BreakChain();
  }
  pending_p_[static_cast<std::size_t>(pending_++)] = predicted_drift_hz;
  SpikeGuard::Decision decision;
  const int decided = guard_.Push(compensated_bias_hz, decided_.data(), &decision);
  std::optional<DriftAlarmEvent> event;
  for (int k = 0; k < decided; ++k) {
    if (n_ == 0) block_start_t_s_ = t_s;
    sum_c_ += decided_[static_cast<std::size_t>(k)];
    sum_p_ += pending_p_[0];
    std::copy(pending_p_.begin() + 1, pending_p_.begin() + pending_, pending_p_.begin());
    --pending_;
    if (++n_ == block_samples_) {
      if (auto closed = CloseBlock()) event = closed;
    }
  }
  return event;
}

std::optional<DriftAlarmEvent> DriftMonitor::CloseBlock() {
  const double c = sum_c_ / static_cast<double>(n_);
  const double p = sum_p_ / static_cast<double>(n_);
  const double start = block_start_t_s_;
  n_ = 0;
  sum_c_ = 0.0;
  sum_p_ = 0.0;
  const bool linked = have_prev_;
  const double prev_start = prev_start_t_s_;
  const double prev_c = prev_c_;
  const double prev_p = prev_p_;
  have_prev_ = true;
  prev_c_ = c;
  prev_p_ = p;
  prev_start_t_s_ = start;
  if (!linked) return std::nullopt;

  const auto slot = static_cast<std::size_t>(head_);
  diffs_[slot] = {c - prev_c, p - prev_p};
  diff_start_t_s_[slot] = prev_start;
  head_ = (head_ + 1) % options_.window_blocks;
  count_ = std::min(count_ + 1, options_.window_blocks);

  close_t_s_ = t_s_;
  last_ = DriftEvidence{};
  unevaluated_.reset();
  Sums full;
  if (!WindowSums(-1, &full)) return std::nullopt;
  const double gain = full.sxy / full.sxx;
  // Whether the window can change the state, without the residual spread:
  // z = (|gain| - tolerance) / se with se > 0, so |gain| <= tolerance
  // never raises (raise_z > 0) and |gain| >= tolerance never clears
  // (clear_z > 0). Only a window that could is given its spread (a
  // median) now.
  const double margin = std::fabs(gain) - options_.gain_tolerance;
  if (alarmed_ ? (margin >= 0.0 && options_.clear_z > 0.0)
               : (margin <= 0.0 && options_.raise_z > 0.0)) {
    unevaluated_ = full;
    return std::nullopt;
  }
  DriftEvidence evidence = Evidence(-1, full);
  last_ = evidence;
  if (!alarmed_) {
    if (evidence.z < options_.raise_z) return std::nullopt;
    // The most informative block left out must still raise it.
    int strongest = 0;
    for (int i = 1; i < count_; ++i) {
      if (std::fabs(diffs_[static_cast<std::size_t>(i)].dp) >
          std::fabs(diffs_[static_cast<std::size_t>(strongest)].dp)) {
        strongest = i;
      }
    }
    Sums without;
    if (!WindowSums(strongest, &without) || Evidence(strongest, without).z < options_.raise_z) {
      return std::nullopt;
    }
    alarmed_ = true;
    ++alarms_raised_;
    evidence.threshold = options_.raise_z;
    return DriftAlarmEvent{true, evidence};
  }
  if (evidence.gain_se <= 0.0 ||
      (options_.gain_tolerance - std::fabs(evidence.gain)) / evidence.gain_se < options_.clear_z) {
    return std::nullopt;
  }
  alarmed_ = false;
  evidence.threshold = options_.clear_z;
  return DriftAlarmEvent{false, evidence};
}

const DriftEvidence& DriftMonitor::last() const {
  if (unevaluated_) {
    last_ = Evidence(-1, *unevaluated_);
    unevaluated_.reset();
  }
  return last_;
}

bool DriftMonitor::WindowSums(int skip, Sums* out) const {
  out->used = count_ - (skip >= 0 ? 1 : 0);
  if (count_ < options_.min_blocks || out->used < 2) return false;
  out->sxx = 0.0;
  out->sxy = 0.0;
  for (int i = 0; i < count_; ++i) {
    if (i == skip) continue;
    const Diff& d = diffs_[static_cast<std::size_t>(i)];
    out->sxx += d.dp * d.dp;
    out->sxy += d.dc * d.dp;
  }
  return out->sxx > 0.0;
}

DriftEvidence DriftMonitor::Evidence(int skip, const Sums& sums) const {
  const double gain = sums.sxy / sums.sxx;
  int m = 0;
  for (int i = 0; i < count_; ++i) {
    if (i == skip) continue;
    const Diff& d = diffs_[static_cast<std::size_t>(i)];
    scratch_[static_cast<std::size_t>(m++)] = std::fabs(d.dc - gain * d.dp);
  }
  auto mid = scratch_.begin() + m / 2;
  std::nth_element(scratch_.begin(), mid, scratch_.begin() + m);
  const double sigma = std::max(1.4826 * *mid, 1e-12);

  DriftEvidence out;
  const int oldest = count_ < options_.window_blocks ? 0 : head_;
  out.window_start_t_s = diff_start_t_s_[static_cast<std::size_t>(oldest)];
  out.window_end_t_s = close_t_s_;
  out.blocks = sums.used;
  out.gain = gain;
  out.gain_se = sigma / std::sqrt(sums.sxx);
  out.tolerance = options_.gain_tolerance;
  out.z = (std::fabs(gain) - options_.gain_tolerance) / out.gain_se;
  out.excitation_hz = std::sqrt(sums.sxx / sums.used);
  out.residual_sigma_hz = sigma;
  return out;
}

}  // namespace gyrocomp
