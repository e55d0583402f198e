#ifndef GYROCOMP_CORE_LIVE_LIVE_COMPENSATOR_H_
#define GYROCOMP_CORE_LIVE_LIVE_COMPENSATOR_H_

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/live/spike_guard.h"
#include "core/model/compensator.h"
#include "core/model/model.h"

namespace gyrocomp {

// Options of the live path; every field has its default documented.
struct LiveOptions {
  // The intensity monitor's glitch and stuck-value guard (spike_guard.h):
  // glitches decided within 3 samples, stuck runs bridged up to 60.
  SpikeGuardOptions intensity;
  // A spacing of t_s over gap_factor model periods is a gap: the
  // round(dt / period) - 1 missing samples are bridged.
  double gap_factor = 1.5;
  // Bridge gaps at all. Off when the stream runs at another period than the
  // model's (allow_period_mismatch): the samples are then compensated one
  // model step each, as they come.
  bool bridge_gaps = true;
  // Longest gap bridged, s; a longer one restarts the record's feature and
  // guard state (the drift carries on) and flags kGapReset.
  double max_bridged_gap_s = 1800.0;
  // A measured intensity more than this fraction of the training range's
  // span below its minimum or above its maximum (the model's Normaliser) is
  // flagged kIntensityOutOfRange.
  double intensity_range_margin = 0.1;
  // How the model's ensemble runs: its compiled form where one applies (the
  // default, what every caller runs); kExact only for reference runs (tests
  // and benchmarks of the compiled form).
  StreamingCompensator::Evaluation evaluation = StreamingCompensator::Evaluation::kCompiled;
};

// Counts of what the live path did in the current record.
struct LiveCounts {
  std::int64_t glitch_samples = 0;   // intensity samples bridged as glitches
  std::int64_t stuck_samples = 0;    // intensity samples bridged as stuck
  std::int64_t gaps = 0;             // gaps bridged
  std::int64_t missing_samples = 0;  // samples those gaps lacked
  std::int64_t gap_resets = 0;       // gaps over the limit (state restarted)
};

// What the live path fed the model's StreamingCompensator in one record, so
// its drift can be reproduced outside gyrocomp from the same values
// (docs/MATLAB.md). Only offline callers keep one (`gyrocomp apply
// --format mat`); a stream never does.
struct LiveDecisionLog {
  // Every intensity value the compensator advanced on, in order: the
  // guard's decisions and the gap bridges' straight-line values, V.
  std::vector<double> decided_intensity_v;
  // Per raw sample: how many values of decided_intensity_v its answer used;
  // its predicted_drift_hz is the drift after that many (0 for none).
  std::vector<std::int64_t> decided_through;
  // Positions p in decided_intensity_v before which the features restarted
  // (a gap over max_bridged_gap_s; the drift carries on), ascending.
  std::vector<std::int64_t> feature_restarts;
};

// The live compensation pipeline (docs/METHOD.md "The live path"), the one
// every caller runs: the Compensate stream, LocalCompensator, `gyrocomp
// apply`, `score`, Evaluate, the reproduction and training's held-out
// scores. Per sample, causally:
//   1. gap: a spacing over gap_factor periods is bridged with the missing
//      samples' intensity on the straight line from the last decided value
//      to this sample's (their drift steps are added, no output is made for
//      them); over max_bridged_gap_s the features restart instead;
//   2. intensity guard (SpikeGuard): glitches and stuck runs are held for at
//      most max_hold (3) / max_stuck (60) samples, then bridged or replayed;
//   3. the decided intensity samples drive the model's StreamingCompensator
//      (features, hop tracking, ensemble, drift sum);
//   4. the sample is answered at once (flags: core/live/sample_flags.h) with
//        compensated_bias_hz = bias_hz - D,   D the drift after the last
//      decided sample; while a decision is held, D lags by the held samples
//      and the later answers carry the correction. The bias itself is never
//      altered (a bias spike is not drift).
// State is O(1) per stream (the guard's held run, a few scalars, fixed
// buffers sized here); StepBatch does not allocate; the outputs and flags
// are bit-identical however a record is split into StepBatch calls.
//
// Thread safety: one instance per stream; the Model may be shared.
class LiveCompensator {
 public:
  // REQUIRES: model->sample_period_s > 0; options as SpikeGuard requires.
  explicit LiveCompensator(std::shared_ptr<const Model> model, const LiveOptions& options = {});

  // Forget the current record; the next sample is the record's first.
  void StartRecord();

  // The next t_s.size() samples of the current record. flags may be empty
  // (not wanted) or the same size (core/live/sample_flags.h bits), and so
  // may drift_sigma_hz: the answer's confidence, the 1-sigma of the
  // predicted drift's error (Model::confidence_scale times the members'
  // drift spread after the values the answer used; 0 for a model without
  // confidence).
  // REQUIRES: equal sizes; values finite and t_s strictly increasing within
  // the record (RecordCursor checks both).
  void StepBatch(std::span<const double> t_s, std::span<const double> bias_hz,
                 std::span<const double> intensity_v, std::span<double> compensated_bias_hz,
                 std::span<double> predicted_drift_hz, std::span<std::uint32_t> flags,
                 std::span<double> drift_sigma_hz = {});

  LiveCounts record_counts() const;
  // Appends what this record feeds the model to *log from here on (null:
  // nothing, the default); StartRecord() clears it. Allocates per batch
  // while set. REQUIRES: *log outlives its use here.
  void set_decision_log(LiveDecisionLog* log) { log_ = log; }
  const Model& model() const { return compensator_.model(); }
  const LiveOptions& options() const { return options_; }

 private:
  // Raw samples per pass; the decided buffer holds their emissions.
  static constexpr std::size_t kChunk = 256;
  static constexpr std::size_t kDecidedCapacity = kChunk + SpikeGuard::kMaxStuckLimit + 1;

  // Feeds decided_[0..count) to the compensator, drift into drift_after_.
  void AdvanceDecided(std::size_t count);
  // Before sample at t_s: bridges or restarts for a gap; returns its flag.
  std::uint32_t HandleGap(double t_s, double intensity_v, bool* accepted);

  std::shared_ptr<const Model> model_;
  LiveOptions options_;
  StreamingCompensator compensator_;
  SpikeGuard guard_;
  LiveCounts counts_;
  std::int64_t samples_ = 0;  // raw samples of the current record
  double last_t_s_ = 0.0;
  double max_gap_samples_ = 0.0;
  std::array<double, kDecidedCapacity> decided_{};
  std::array<double, kDecidedCapacity> drift_after_{};
  std::array<std::uint8_t, kDecidedCapacity> untracked_after_{};
  std::array<double, kDecidedCapacity> spread_after_{};
  std::array<std::uint32_t, kChunk> through_{};  // decided values through raw j
  LiveDecisionLog* log_ = nullptr;
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_LIVE_LIVE_COMPENSATOR_H_
