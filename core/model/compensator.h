#ifndef GYROCOMP_CORE_MODEL_COMPENSATOR_H_
#define GYROCOMP_CORE_MODEL_COMPENSATOR_H_

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "Eigen/Core"
#include "core/data/hop_filter.h"
#include "core/data/record.h"
#include "core/model/model.h"
#include "core/nn/block_evaluator.h"
#include "core/nn/compiled_ensemble.h"

namespace gyrocomp {

// Drift reconstruction (SEED-METHOD step 6): the predicted normalised steps
// are summed into a drift curve and de-normalised,
//   D_0 = D_1 = 0,  D_t = D_{t-1} + (b_max - b_min) * ŷ_t   (t >= 2),
//   compensated_t = b_t - D_t.
// A mean offset is irrelevant to the bias std, so D starts at zero.
struct Compensation {
  std::vector<double> compensated_bias_hz;
  std::vector<double> predicted_drift_hz;
};

// Whole record at once. The record is used as given (no preprocessing).
// StreamingCompensator::StepBatch over the whole record.
Compensation CompensateRecord(const Model& model, const Record& record);

// Sample-by-sample compensation with O(1) state per record: the last two
// normalised intensities and the accumulated drift (and, for a model with
// hop tracking, the hop state: a hop candidate's step is added one sample
// late, with the next sample's; core/data/hop_filter.h). For an anchored
// model of {3, H, 1} members (every recipe's but linear's) the ensemble runs
// in its compiled form (core/model/compiled_model.h: members folded into one
// pass, the anchor's still pass tabulated), whose steps differ from
// Model::PredictStep's by at most compiled()->step_error_bound(); every
// caller (Compensate streams, LocalCompensator, scoring) runs this one path.
// Step() and StepBatch() do not allocate (the block workspace is sized in the constructor) and give
// bit-identical numbers to CompensateRecord() on the same record, however a
// record is split into Step and StepBatch calls.
//
// Thread safety: one instance per stream; the Model may be shared.
class StreamingCompensator {
 public:
  // How the ensemble runs: kCompiled (the default, what every caller uses)
  // takes the compiled form where one applies; kExact always evaluates the
  // members through BlockEvaluator / Network::Forward, the reference the
  // compiled form is tested and benchmarked against.
  enum class Evaluation { kCompiled, kExact };
  explicit StreamingCompensator(std::shared_ptr<const Model> model,
                                Evaluation evaluation = Evaluation::kCompiled);

  // Forget the current record's state; the next Step() is sample 0.
  void StartRecord();
  // As StartRecord() but the drift carries on from its current value: the
  // features (and the hop state) start afresh, the compensated output does
  // not jump. For a record whose intensity history was lost (a long gap).
  void RestartFeatures();

  struct Output {
    double compensated_bias_hz;
    double predicted_drift_hz;
  };
  Output Step(double bias_hz, double intensity_v);

  // The next bias_hz.size() samples of the current record at once: the
  // outputs Step() would give sample by sample, bit for bit, about 4x
  // faster (compensator_bench) because the networks run over blocks of
  // BlockEvaluator::kBlockSize samples (core/nn/block_evaluator.h) in one
  // pass that also builds the features.
  // REQUIRES: all four spans have the same size.
  void StepBatch(std::span<const double> bias_hz, std::span<const double> intensity_v,
                 std::span<double> compensated_bias_hz, std::span<double> predicted_drift_hz);

  // The drift part of Step() / StepBatch() alone: feeds the next intensity
  // sample(s) of the record and returns (writes) the drift D after each,
  // bit-identical to the predicted_drift_hz those would give. For callers
  // that decide the intensity sequence themselves (core/live).
  // AdvanceBatch also writes, per sample, what `trace` asks for.
  // REQUIRES (AdvanceBatch): drift_after_hz the size of intensity_v, each
  // span of `trace` empty (not wanted) or that size too.
  struct Trace {
    std::span<std::uint8_t> untracked;  // mode_untracked() after the sample
    std::span<double> spread_hz;        // drift_spread_hz() after the sample
  };
  double Advance(double intensity_v);
  void AdvanceBatch(std::span<const double> intensity_v, std::span<double> drift_after_hz,
                    const Trace& trace = {});

  // D after the last sample fed (0 at a record's start).
  double drift_hz() const { return drift_hz_; }
  // The last decided sample's hop state is no mode the training records
  // reached (HopModes::Known), so its drift carries the start mode's level
  // (Model::ModeLevel). Always false for a model without hop tracking.
  bool mode_untracked() const { return mode_untracked_; }
  // For a model with confidence (Model::has_confidence), each member's own
  // steps are also summed into its own drift D_k, de-normalised like D; the
  // spread is the sample std over members of D_k, Hz (0 at a record's start
  // and for a model without confidence). It does not change D.
  double drift_spread_hz() const;

  const Model& model() const { return *model_; }
  long samples_in_record() const { return index_; }
  // The compiled form this compensator runs, or null (members evaluated
  // through Network / BlockEvaluator).
  const CompiledEnsemble* compiled() const { return compiled_.get(); }

 private:
  static constexpr int kBlock = BlockEvaluator::kBlockSize;

  // Step() of a model with hop tracking: the features come from the
  // HopFilter, each decided sample adds its ensemble step and the change of
  // the mode level (Model::ModeLevel).
  double AdvanceWithHops(double intensity_v);

  // StepBatch() of a model with hop tracking from sample t on: the HopFilter
  // fills a block with the decided samples' features (in order, up to
  // kBlock columns), the ensemble runs over it, and the steps are applied in
  // column order, each sample's output written once the columns emitted up
  // to and including it are applied: the additions StepWithHops() makes.
  // Returns the first sample not processed (runs shorter than
  // `min_block` are left to Step()).
  std::size_t StepBlocksWithHops(std::size_t t, std::size_t min_block,
                                 std::span<const double> intensity_v,
                                 std::span<double> drift_after_hz, const Trace& trace);
  // D += span * mean step (and, tracking the spread, D_k += span * step_k)
  // for one decided sample; member_steps as Model::PredictStep writes them.
  void AddStep(double mean_step, const double* member_steps, std::size_t stride);
  // Column `column`'s member steps in member_block_ (stride kBlock), or
  // null without spread tracking.
  const double* BlockMembers(int column) const;
  // The mean step of one feature vector (and, when member_steps is not
  // null, each member's): the compiled form's, else Model::PredictStep's.
  double PredictStep(const double features[3], double* member_steps) const;
  // Writes what `trace` asks for at sample t.
  void WriteTrace(const Trace& trace, std::size_t t) const;

  // The ensemble's mean step (Model::PredictStep's operations, lane by
  // lane) for columns [0, count) of block_x_, into step[0..count); tracking
  // the spread, member k's own step of column j into member_block_(j, k).
  // REQUIRES: 0 < count <= kBlock.
  void BlockSteps(int count, double* step);

  std::shared_ptr<const Model> model_;
  std::shared_ptr<const CompiledEnsemble> compiled_;  // null: not compiled
  // One forward-only evaluator per distinct member shape (one for every
  // recipe's models), shared by the members of that shape.
  std::vector<BlockEvaluator> evaluators_;
  std::vector<std::size_t> member_evaluator_;  // member -> its evaluator
  Eigen::MatrixXd block_x_;                    // kNumFeatures x kBlock features
  Eigen::MatrixXd block_still_;                // [Ī, 0, 0] columns (anchored)
  long index_ = 0;
  double prev_i_ = 0.0;      // Ī_{t-1}
  double prev_di_ = 0.0;     // ΔĪ_{t-1}
  double drift_hz_ = 0.0;    // D_{t-1}
  HopFilter hop_filter_;     // hop tracking only
  double mode_level_ = 0.0;  // mode level of the last decided sample
  bool mode_untracked_ = false;
  // Spread tracking (a model with confidence) only.
  bool track_spread_ = false;
  std::vector<double> member_drift_hz_;  // D_k
  std::vector<double> member_step_;      // one sample's member steps
  Eigen::MatrixXd member_block_;         // kBlock x members: a block's member steps
                                         // (spread tracking or compiled form)
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_COMPENSATOR_H_
