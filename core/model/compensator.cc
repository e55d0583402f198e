#include "core/model/compensator.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/data/features.h"
#include "core/model/compiled_model.h"

namespace gyrocomp {

Compensation CompensateRecord(const Model& model, const Record& record) {
  const std::size_t n = record.size();
  Compensation out;
  out.compensated_bias_hz.resize(n);
  out.predicted_drift_hz.resize(n);
  // Non-owning pointer: the caller's model outlives this call.
  StreamingCompensator compensator(
      std::shared_ptr<const Model>(std::shared_ptr<const Model>(), &model));
  compensator.StepBatch(record.bias_hz, record.intensity_v, out.compensated_bias_hz,
                        out.predicted_drift_hz);
  return out;
}

StreamingCompensator::StreamingCompensator(std::shared_ptr<const Model> model,
                                           Evaluation evaluation)
    : model_(std::move(model)),
      compiled_(evaluation == Evaluation::kCompiled ? CompiledEnsembleOf(*model_) : nullptr),
      block_x_(Eigen::MatrixXd::Zero(kNumFeatures, kBlock)),
      block_still_(Eigen::MatrixXd::Zero(kNumFeatures, kBlock)),
      hop_filter_(model_->hops.rule) {
  static_assert(CompiledEnsemble::kBlockSize == kBlock);
  std::vector<const Network*> shapes;  // the first member of each shape
  for (const Network& net : model_->ensemble) {
    std::size_t e = 0;
    while (e < shapes.size() && shapes[e]->layer_sizes() != net.layer_sizes()) ++e;
    if (e == shapes.size()) {
      shapes.push_back(&net);
      evaluators_.emplace_back(net);
    }
    member_evaluator_.push_back(e);
  }
  if (model_->has_confidence()) {
    track_spread_ = true;
    const std::size_t members = model_->ensemble.size();
    member_drift_hz_.assign(members, 0.0);
    member_step_.assign(members, 0.0);
  }
  if (track_spread_ || compiled_ != nullptr) {
    member_block_ =
        Eigen::MatrixXd::Zero(kBlock, static_cast<Eigen::Index>(model_->ensemble.size()));
  }
}

double StreamingCompensator::PredictStep(const double features[3], double* member_steps) const {
  if (compiled_ != nullptr) return compiled_->Step(features, member_steps);
  return model_->PredictStep(features, member_steps);
}

double StreamingCompensator::drift_spread_hz() const {
  if (!track_spread_) return 0.0;
  const double members = static_cast<double>(member_drift_hz_.size());
  double mean = 0.0;
  for (double d : member_drift_hz_) mean += d;
  mean /= members;
  double sq = 0.0;
  for (double d : member_drift_hz_) sq += (d - mean) * (d - mean);
  return std::sqrt(sq / (members - 1.0));
}

void StreamingCompensator::AddStep(double mean_step, const double* member_steps,
                                   std::size_t stride) {
  const double span = model_->normaliser.bias_span_hz();
  drift_hz_ += span * mean_step;
  if (!track_spread_) return;
  for (std::size_t k = 0; k < member_drift_hz_.size(); ++k) {
    member_drift_hz_[k] += span * member_steps[k * stride];
  }
}

const double* StreamingCompensator::BlockMembers(int column) const {
  return track_spread_ ? member_block_.data() + column : nullptr;
}

void StreamingCompensator::WriteTrace(const Trace& trace, std::size_t t) const {
  if (!trace.untracked.empty()) trace.untracked[t] = mode_untracked_;
  if (!trace.spread_hz.empty()) trace.spread_hz[t] = drift_spread_hz();
}

void StreamingCompensator::StartRecord() {
  RestartFeatures();
  drift_hz_ = 0.0;
  std::fill(member_drift_hz_.begin(), member_drift_hz_.end(), 0.0);
}

void StreamingCompensator::RestartFeatures() {
  index_ = 0;
  prev_i_ = 0.0;
  prev_di_ = 0.0;
  hop_filter_.Reset();
  mode_level_ = 0.0;
  mode_untracked_ = false;
}

double StreamingCompensator::AdvanceWithHops(double intensity_v) {
  const Normaliser& norm = model_->normaliser;
  HopSample decided[2];
  const int count = hop_filter_.Push(norm.NormaliseIntensity(intensity_v), decided);
  for (int k = 0; k < count; ++k) {
    const double features[kNumFeatures] = {decided[k].u, decided[k].du, decided[k].d2u};
    const double level = model_->ModeLevel(decided[k]);
    double* members = track_spread_ ? member_step_.data() : nullptr;
    AddStep(PredictStep(features, members) + (level - mode_level_), members, 1);
    mode_level_ = level;
    mode_untracked_ = !model_->hops.Known(decided[k].h);
  }
  ++index_;
  return drift_hz_;
}

StreamingCompensator::Output StreamingCompensator::Step(double bias_hz, double intensity_v) {
  const double drift_hz = Advance(intensity_v);
  return {bias_hz - drift_hz, drift_hz};
}

double StreamingCompensator::Advance(double intensity_v) {
  if (model_->hops.enabled()) return AdvanceWithHops(intensity_v);
  const Normaliser& norm = model_->normaliser;
  const double i = norm.NormaliseIntensity(intensity_v);
  if (index_ == 0) {
    prev_i_ = i;
    prev_di_ = 0.0;
  } else {
    const double di = i - prev_i_;
    if (index_ >= kFirstFeatureSample) {
      const double features[kNumFeatures] = {i, di, di - prev_di_};
      // PredictStep sums the members in order then divides, exactly as the
      // batch path does.
      double* members = track_spread_ ? member_step_.data() : nullptr;
      AddStep(PredictStep(features, members), members, 1);
    }
    prev_i_ = i;
    prev_di_ = di;
  }
  ++index_;
  return drift_hz_;
}

void StreamingCompensator::StepBatch(std::span<const double> bias_hz,
                                     std::span<const double> intensity_v,
                                     std::span<double> compensated_bias_hz,
                                     std::span<double> predicted_drift_hz) {
  AdvanceBatch(intensity_v, predicted_drift_hz);
  for (std::size_t t = 0; t < bias_hz.size(); ++t) {
    compensated_bias_hz[t] = bias_hz[t] - predicted_drift_hz[t];
  }
}

void StreamingCompensator::AdvanceBatch(std::span<const double> intensity_v,
                                        std::span<double> drift_after_hz, const Trace& trace) {
  // A block costs about as much as kBlock / 2.5 single Forward() calls
  // (nn_bench: 39 M samples/s batched, 16 M/s one by one), so runs shorter
  // than half a block go through Step(); the numbers are the same.
  constexpr std::size_t kMinBlock = kBlock / 2;
  const std::size_t n = intensity_v.size();
  std::size_t t = 0;
  const auto step_scalar = [&](std::size_t end) {
    for (; t < end; ++t) {
      drift_after_hz[t] = Advance(intensity_v[t]);
      WriteTrace(trace, t);
    }
  };
  // The first samples of a record carry no features, so no network runs.
  while (t < n && index_ < kFirstFeatureSample) step_scalar(t + 1);

  if (model_->hops.enabled()) {
    t = StepBlocksWithHops(t, kMinBlock, intensity_v, drift_after_hz, trace);
    step_scalar(n);
    return;
  }
  const Normaliser& norm = model_->normaliser;
  double step[kBlock];
  while (n - t >= kMinBlock) {
    const int count = static_cast<int>(std::min<std::size_t>(kBlock, n - t));
    // The features Step() would build, one column per sample.
    for (int j = 0; j < count; ++j) {
      const double i = norm.NormaliseIntensity(intensity_v[t + j]);
      const double di = i - prev_i_;
      block_x_(0, j) = i;
      block_x_(1, j) = di;
      block_x_(2, j) = di - prev_di_;
      prev_i_ = i;
      prev_di_ = di;
    }
    BlockSteps(count, step);
    // D_t = D_{t-1} + (b_max - b_min) * mean step.
    for (int j = 0; j < count; ++j, ++t) {
      AddStep(step[j], BlockMembers(j), kBlock);
      drift_after_hz[t] = drift_hz_;
      WriteTrace(trace, t);
    }
    index_ += count;
  }
  step_scalar(n);
}

void StreamingCompensator::BlockSteps(int count, double* step) {
  if (compiled_ != nullptr) {
    // Every lane as compiled_->Step() computes it (member steps in
    // member_block_, stride kBlock, as BlockMembers() reads them).
    compiled_->StepBlock(block_x_.data(), count, step, member_block_.data());
    return;
  }
  const bool anchored = model_->anchored;
  if (anchored) block_still_.row(0) = block_x_.row(0);
  // Members summed in order, each as (f(x) - f(still)) when anchored, then
  // divided by their number.
  double y_x[kBlock];
  std::fill(step, step + count, 0.0);
  for (std::size_t k = 0; k < model_->ensemble.size(); ++k) {
    BlockEvaluator& evaluator = evaluators_[member_evaluator_[k]];
    evaluator.Bind(model_->ensemble[k]);
    evaluator.Forward(block_x_, 0, count);
    double* member =
        track_spread_ ? member_block_.data() + k * static_cast<std::size_t>(kBlock) : nullptr;
    if (!anchored) {
      const double* y = evaluator.outputs();
      for (int j = 0; j < count; ++j) step[j] += y[j];
      if (member != nullptr) std::copy(y, y + count, member);
      continue;
    }
    std::copy(evaluator.outputs(), evaluator.outputs() + count, y_x);
    evaluator.Forward(block_still_, 0, count);
    const double* y_still = evaluator.outputs();
    for (int j = 0; j < count; ++j) step[j] += y_x[j] - y_still[j];
    if (member != nullptr) {
      for (int j = 0; j < count; ++j) member[j] = y_x[j] - y_still[j];
    }
  }
  const double members = static_cast<double>(model_->ensemble.size());
  for (int j = 0; j < count; ++j) step[j] /= members;
}

std::size_t StreamingCompensator::StepBlocksWithHops(std::size_t t, std::size_t min_block,
                                                     std::span<const double> intensity_v,
                                                     std::span<double> drift_after_hz,
                                                     const Trace& trace) {
  const Normaliser& norm = model_->normaliser;
  const std::size_t n = intensity_v.size();
  HopSample decided[kBlock];    // the block's columns
  int columns_through[kBlock];  // columns emitted up to and including sample j
  double step[kBlock];
  while (n - t >= min_block) {
    // Push samples while the next one's columns (at most 2 after a
    // candidate, else 1) still fit.
    int columns = 0;
    int samples = 0;
    while (samples < kBlock && t + static_cast<std::size_t>(samples) < n &&
           columns + (hop_filter_.pending() ? 2 : 1) <= kBlock) {
      const double i = norm.NormaliseIntensity(intensity_v[t + samples]);
      const int emitted = hop_filter_.Push(i, decided + columns);
      for (int k = 0; k < emitted; ++k, ++columns) {
        block_x_(0, columns) = decided[columns].u;
        block_x_(1, columns) = decided[columns].du;
        block_x_(2, columns) = decided[columns].d2u;
      }
      columns_through[samples++] = columns;
    }
    if (columns > 0) BlockSteps(columns, step);
    // Each decided sample adds its step and the change of the mode level.
    int c = 0;
    for (int j = 0; j < samples; ++j, ++t) {
      for (; c < columns_through[j]; ++c) {
        const double level = model_->ModeLevel(decided[c]);
        AddStep(step[c] + (level - mode_level_), BlockMembers(c), kBlock);
        mode_level_ = level;
        mode_untracked_ = !model_->hops.Known(decided[c].h);
      }
      drift_after_hz[t] = drift_hz_;
      WriteTrace(trace, t);
    }
    index_ += samples;
  }
  return t;
}

}  // namespace gyrocomp
