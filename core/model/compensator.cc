#include "core/model/compensator.h"

#include <algorithm>
#include <utility>

#include "core/data/features.h"

namespace gyrocomp {

Compensation CompensateRecord(const Model& model, const Record& record) {
  const std::size_t n = record.size();
  Compensation out;
  out.compensated_bias_hz.resize(n);
  out.predicted_drift_hz.resize(n);
  // Non-owning pointer: the caller's model outlives this call.
  StreamingCompensator compensator(
      std::shared_ptr<const Model>(std::shared_ptr<const Model>(), &model));
  compensator.StepBatch(record.bias_hz, record.intensity_v,
                        out.compensated_bias_hz, out.predicted_drift_hz);
  return out;
}

StreamingCompensator::StreamingCompensator(std::shared_ptr<const Model> model)
    : model_(std::move(model)),
      block_x_(Eigen::MatrixXd::Zero(kNumFeatures, kBlock)),
      block_still_(Eigen::MatrixXd::Zero(kNumFeatures, kBlock)),
      hop_filter_(model_->hops.rule) {
  std::vector<const Network*> shapes;  // the first member of each shape
  for (const Network& net : model_->ensemble) {
    std::size_t e = 0;
    while (e < shapes.size() && shapes[e]->layer_sizes() != net.layer_sizes())
      ++e;
    if (e == shapes.size()) {
      shapes.push_back(&net);
      evaluators_.emplace_back(net);
    }
    member_evaluator_.push_back(e);
  }
}

void StreamingCompensator::StartRecord() {
  index_ = 0;
  prev_i_ = 0.0;
  prev_di_ = 0.0;
  drift_hz_ = 0.0;
  hop_filter_.Reset();
  mode_level_ = 0.0;
}

StreamingCompensator::Output StreamingCompensator::StepWithHops(double bias_hz,
                                                                double intensity_v) {
  const Normaliser& norm = model_->normaliser;
  HopSample decided[2];
  const int count = hop_filter_.Push(norm.NormaliseIntensity(intensity_v), decided);
  for (int k = 0; k < count; ++k) {
    const double features[kNumFeatures] = {decided[k].u, decided[k].du, decided[k].d2u};
    const double level = model_->ModeLevel(decided[k]);
    const double step = model_->PredictStep(features) + (level - mode_level_);
    mode_level_ = level;
    drift_hz_ += norm.bias_span_hz() * step;
  }
  ++index_;
  return {bias_hz - drift_hz_, drift_hz_};
}

StreamingCompensator::Output StreamingCompensator::Step(double bias_hz,
                                                        double intensity_v) {
  if (model_->hops.enabled()) return StepWithHops(bias_hz, intensity_v);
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
      drift_hz_ += norm.bias_span_hz() * model_->PredictStep(features);
    }
    prev_i_ = i;
    prev_di_ = di;
  }
  ++index_;
  return {bias_hz - drift_hz_, drift_hz_};
}

void StreamingCompensator::StepBatch(std::span<const double> bias_hz,
                                     std::span<const double> intensity_v,
                                     std::span<double> compensated_bias_hz,
                                     std::span<double> predicted_drift_hz) {
  // A block costs about as much as kBlock / 2.5 single Forward() calls
  // (nn_bench: 39 M samples/s batched, 16 M/s one by one), so runs shorter
  // than half a block go through Step(); the numbers are the same.
  constexpr std::size_t kMinBlock = kBlock / 2;
  const std::size_t n = bias_hz.size();
  std::size_t t = 0;
  const auto step_scalar = [&](std::size_t end) {
    for (; t < end; ++t) {
      const Output o = Step(bias_hz[t], intensity_v[t]);
      compensated_bias_hz[t] = o.compensated_bias_hz;
      predicted_drift_hz[t] = o.predicted_drift_hz;
    }
  };
  // The first samples of a record carry no features, so no network runs.
  // Hop tracking decides some samples a sample late: sample by sample.
  while (t < n && (index_ < kFirstFeatureSample || model_->hops.enabled())) step_scalar(t + 1);

  const Normaliser& norm = model_->normaliser;
  const bool anchored = model_->anchored;
  const double members = static_cast<double>(model_->ensemble.size());
  double step_sum[kBlock];
  double y_x[kBlock];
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
    if (anchored) block_still_.row(0) = block_x_.row(0);
    // Members summed in order, each as (f(x) - f(still)) when anchored:
    // the operations of Model::PredictStep, lane by lane.
    std::fill(step_sum, step_sum + count, 0.0);
    for (std::size_t k = 0; k < model_->ensemble.size(); ++k) {
      BlockEvaluator& evaluator = evaluators_[member_evaluator_[k]];
      evaluator.Bind(model_->ensemble[k]);
      evaluator.Forward(block_x_, 0, count);
      if (!anchored) {
        const double* y = evaluator.outputs();
        for (int j = 0; j < count; ++j) step_sum[j] += y[j];
        continue;
      }
      std::copy(evaluator.outputs(), evaluator.outputs() + count, y_x);
      evaluator.Forward(block_still_, 0, count);
      const double* y_still = evaluator.outputs();
      for (int j = 0; j < count; ++j) step_sum[j] += y_x[j] - y_still[j];
    }
    // D_t = D_{t-1} + (b_max - b_min) * mean step.
    for (int j = 0; j < count; ++j, ++t) {
      drift_hz_ += norm.bias_span_hz() * (step_sum[j] / members);
      compensated_bias_hz[t] = bias_hz[t] - drift_hz_;
      predicted_drift_hz[t] = drift_hz_;
    }
    index_ += count;
  }
  step_scalar(n);
}

}  // namespace gyrocomp
