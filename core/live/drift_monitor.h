#ifndef GYROCOMP_CORE_LIVE_DRIFT_MONITOR_H_
#define GYROCOMP_CORE_LIVE_DRIFT_MONITOR_H_

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/live/spike_guard.h"

namespace gyrocomp {

// Options of DriftMonitor; every field has its default documented.
struct DriftMonitorOptions {
  // Length of one averaging block, s (rounded to whole model periods).
  double block_s = 60.0;
  // Blocks in the sliding window the gain is estimated on (2 h): long
  // enough that a healthy model's errors of either sign at different events
  // average out, while an aged gyro's error, of one sign at every event,
  // adds up.
  int window_blocks = 120;
  // Fewest block differences in the window before any verdict.
  int min_blocks = 8;
  // |gain| the model may be off by before compensation counts as no longer
  // doing its job (docs/METHOD.md "Drift alarms" has the measured spread of
  // healthy and aged gyros).
  double gain_tolerance = 0.1;
  // Raise: (|gain| - tolerance) / se >= raise_z, on the whole window and on
  // the window without its most informative block (one event, e.g. a single
  // badly predicted mode hop, never raises an alarm alone).
  double raise_z = 3.0;
  // Clear: (tolerance - |gain|) / se >= clear_z: the gain is shown to be
  // within tolerance. Without excitation an alarm therefore stays raised.
  double clear_z = 2.0;
};

// The evidence behind an alarm or its clearing: the last window's estimate.
struct DriftEvidence {
  double window_start_t_s = 0.0;  // first sample of the window's first block
  double window_end_t_s = 0.0;    // last sample of its last block
  int blocks = 0;                 // block differences in the window
  // Residual drift gain: the compensated bias's block-to-block change per
  // unit change of the predicted drift. 0 when the model is right; +0.3
  // when the gyro drifts 30 % more than the model predicts; -1 when the
  // predicted drift is not there at all (e.g. monitor drift).
  double gain = 0.0;
  double gain_se = 0.0;  // its standard error
  // (|gain| - tolerance) / gain_se: the alarm's statistic.
  double z = 0.0;
  double tolerance = 0.0;  // DriftMonitorOptions::gain_tolerance
  double threshold = 0.0;  // raise_z (a raise) or clear_z (a clear)
  // RMS block-to-block change of the predicted drift over the window, Hz:
  // how much the window excited the model.
  double excitation_hz = 0.0;
  // Robust (1.4826 MAD) std of the gain fit's residuals, Hz.
  double residual_sigma_hz = 0.0;
};

struct DriftAlarmEvent {
  bool raised = false;  // true: alarm raised; false: alarm cleared
  DriftEvidence evidence;
};

// A per-stream monitor of the compensated output (docs/METHOD.md "Drift
// alarms"): does the model still predict the drift the gyro shows?
//
// Per block of block_s, the compensated bias c (deglitched causally by the
// scoring SpikeGuard, live_score.h) and the predicted drift p are averaged;
// with consecutive block means, the fit
//   c_{k+1} - c_k = gain * (p_{k+1} - p_k) + e_k
// through the origin over the last window_blocks differences estimates how
// much of the predicted drift's change is wrong. Differencing turns the
// bias random walk and slow noise into a stationary e_k; the residual std
// is estimated robustly, so gain_se = sigma_e / sqrt(sum of squared p
// changes) shrinks only when the drift actually moved. A healthy stream
// with nothing happening therefore never alarms, and an aged gyro alarms at
// its first well-excited window (a start-up, mode hops, current steps).
//
// Samples flagged kIntensityHeld (their drift lags) are skipped; a gap
// (kGapBridged, kGapReset) breaks the block chain, as does StartRecord().
// The alarm state survives records: a raised alarm stays raised until a
// window shows the gain within tolerance.
//
// State is O(window_blocks); Add does not allocate after construction.
// Thread safety: one instance per stream.
class DriftMonitor {
 public:
  // REQUIRES: sample_period_s > 0, block_s > 0, 2 <= min_blocks <=
  // window_blocks.
  DriftMonitor(double sample_period_s, const DriftMonitorOptions& options = {});

  // The next sample is a record's first.
  void StartRecord();

  // One answered sample (the Compensate stream's output and flags). Returns
  // an event when this sample closes a block whose window raises or clears
  // the alarm.
  std::optional<DriftAlarmEvent> Add(double t_s, double compensated_bias_hz,
                                     double predicted_drift_hz, std::uint32_t flags);

  bool alarmed() const { return alarmed_; }
  // The window's estimate as of the last closed block: blocks 0 before the
  // first fit and when the window at that block could not be fitted (too
  // few blocks, or the predicted drift never moved). Computed on first
  // use after each block (CloseBlock needs the residual spread only when
  // the window could raise or clear the alarm).
  const DriftEvidence& last() const;
  std::int64_t alarms_raised() const { return alarms_raised_; }
  const DriftMonitorOptions& options() const { return options_; }

 private:
  struct Diff {
    double dc = 0.0;
    double dp = 0.0;
  };
  // The fit's sums over the window, optionally without diffs_[skip].
  struct Sums {
    double sxx = 0.0;  // sum of dp^2
    double sxy = 0.0;  // sum of dc * dp
    int used = 0;      // differences summed
  };
  void BreakChain();
  std::optional<DriftAlarmEvent> CloseBlock();
  // False when the window has too few blocks or no excitation (sxx 0).
  bool WindowSums(int skip, Sums* out) const;
  // The full estimate from the sums (the residual spread is a median).
  DriftEvidence Evidence(int skip, const Sums& sums) const;

  DriftMonitorOptions options_;
  long block_samples_ = 1;
  SpikeGuard guard_;
  std::array<double, SpikeGuard::kMaxHoldLimit + 1> pending_p_{};  // FIFO of p
  int pending_ = 0;
  std::vector<double> decided_;  // guard output scratch
  // The open block.
  long n_ = 0;
  double sum_c_ = 0.0;
  double sum_p_ = 0.0;
  double block_start_t_s_ = 0.0;
  double t_s_ = 0.0;  // last sample's time
  // The previous closed block of the chain.
  bool have_prev_ = false;
  double prev_c_ = 0.0;
  double prev_p_ = 0.0;
  double prev_start_t_s_ = 0.0;
  // Window ring of block differences and their start times.
  std::vector<Diff> diffs_;
  std::vector<double> diff_start_t_s_;
  int head_ = 0;                         // next slot
  int count_ = 0;                        // diffs in the window
  mutable std::vector<double> scratch_;  // residuals for the median
  double close_t_s_ = 0.0;               // t_s_ when the last block closed
  bool alarmed_ = false;
  std::int64_t alarms_raised_ = 0;
  mutable DriftEvidence last_;
  // The last closed block's window sums while last_ is still to be
  // computed from them.
  mutable std::optional<Sums> unevaluated_;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_LIVE_DRIFT_MONITOR_H_
