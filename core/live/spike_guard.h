#ifndef GYROCOMP_CORE_LIVE_SPIKE_GUARD_H_
#define GYROCOMP_CORE_LIVE_SPIKE_GUARD_H_

#include <array>
#include <cstdint>

namespace gyrocomp {

// Options of SpikeGuard; every field has its default documented.
struct SpikeGuardOptions {
  // Longest run of suspect samples that can still be a glitch, and so the
  // longest a decision is held: a run that has not come back after
  // max_hold samples is a real change (decided at the next sample). 3
  // covers a burst of 3 adjacent glitch samples.
  int max_hold = 3;
  // A held sample followed by one that continues the line from the last
  // accepted value through it (within ramp_fraction of the jump) is a fast
  // smooth change, decided at once: a glitch comes back or sits still, a
  // discharge transient keeps going.
  double ramp_fraction = 0.5;
  // A sample is suspect when its innovation (distance from the prediction
  // x_{t-1} + slope) exceeds threshold * scale, scale the running mean
  // absolute innovation of accepted samples (about 0.8 sigma for Gaussian
  // innovations, so 8 is about 6.4 sigma).
  double threshold = 8.0;
  // Samples accepted untested at the start, to learn the scale.
  int warm_up = 8;
  // EWMA weights of the scale (mean |innovation|) and of the slope (mean
  // difference).
  double scale_alpha = 1.0 / 32.0;
  double slope_alpha = 0.5;
  // Floor of the scale in the units of the values: keeps a noise-free
  // signal from flagging rounding.
  double min_scale = 1e-9;
  // Bridge runs of exactly repeated values (a stuck or saturated monitor):
  // the run is held and, when a different value arrives, replaced by the
  // straight line to it. Runs longer than max_stuck are passed on as
  // measured. Off for a quantised signal (a bias reading repeats by chance).
  bool bridge_stuck = true;
  int max_stuck = 60;
};

// A causal glitch and stuck-value filter with a bounded delay, O(1) state
// and no allocation.
//
// Push(x) takes the next raw value and returns the values whose decision is
// final, oldest first: usually just x; none while a run is held; the held
// run and x when the run is decided:
//   - a suspect run that comes back within (run length + 1) thresholds of
//     the prediction made before it (within max_hold samples) is a glitch: its values become the
//     straight line from the last accepted value to the returning one;
//   - a suspect run that has not come back after max_hold samples, or whose
//     second sample continues the line through the first (a ramp), is a
//     real change (a mode hop, a current step): its values are emitted as
//     measured, so what follows sees exactly the unfiltered sequence; the
//     slope restarts at the last difference and the scale is raised to the
//     change's curvature, so the rest of a fast transient is not held again;
//   - a run of values equal to the last accepted one is held up to
//     max_stuck samples and bridged the same way when it ends.
// The delay is therefore at most max_hold samples (3) for glitches and mode
// hops, one for a ramp, and max_stuck (60) for a stuck monitor; every
// emitted value is final.
//
// Thread safety: one instance per signal stream.
class SpikeGuard {
 public:
  // The most values one Push or Flush can emit.
  static constexpr int kMaxHoldLimit = 16;
  static constexpr int kMaxStuckLimit = 1000;

  // REQUIRES: 1 <= max_hold <= kMaxHoldLimit, 1 <= max_stuck <=
  // kMaxStuckLimit, threshold > 0, warm_up >= 2, alphas in (0, 1].
  explicit SpikeGuard(const SpikeGuardOptions& options = {});

  int max_emit() const;

  // Forgets the signal; the next Push is its first value.
  void Reset();

  // What Push decided about the run it closed, for flags.
  enum class Decision { kNone, kHeld, kGlitch, kEvent, kStuckHeld, kStuckBridged, kStuck };

  // Feeds x; writes the decided values to out[0..return value).
  // REQUIRES: out has max_emit() entries, x finite.
  int Push(double x, double* out, Decision* decision);

  // Emits any held run as measured (before a gap): out[0..return value).
  int Flush(double* out);

  // Accepts x untested after `missing` values that never came (a gap
  // bridged by the caller on the straight line from last_value() to x):
  // the slope becomes the gap's mean difference and the guard warms up
  // again (the next warm_up values are accepted untested).
  void AcceptAfterGap(double x, long missing);

  // The last decided value. REQUIRES: at least one value decided.
  double last_value() const { return x1_; }
  bool holding() const { return mode_ != Mode::kNormal && mode_ != Mode::kStuckLong; }
  long values() const { return count_; }

  // Samples replaced so far since the last Reset: glitch samples and
  // bridged stuck samples.
  std::int64_t glitch_samples() const { return glitch_samples_; }
  std::int64_t stuck_samples() const { return stuck_samples_; }

 private:
  enum class Mode { kNormal, kSuspect, kStuck, kStuckLong };

  double Threshold() const;
  bool OnRamp(double x) const;
  // Writes the held run as the straight line from the last accepted value
  // to x into out[0..held_) and accepts it.
  void BridgeTo(double x, double* out);
  // Accepts x as decided and measured, updating slope and scale.
  void Accept(double x, bool learn_scale);

  SpikeGuardOptions options_;
  Mode mode_ = Mode::kNormal;
  long count_ = 0;       // values pushed since Reset
  double x1_ = 0.0;      // last decided value
  double slope_ = 0.0;   // EWMA of decided differences
  double scale_ = 0.0;   // EWMA of |innovation| of accepted values
  double last_d_ = 0.0;  // last decided difference
  int held_ = 0;         // suspect values held, or stuck run length
  std::array<double, kMaxHoldLimit> held_values_{};
  std::int64_t glitch_samples_ = 0;
  std::int64_t stuck_samples_ = 0;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_LIVE_SPIKE_GUARD_H_
