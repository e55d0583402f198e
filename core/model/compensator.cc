#include "core/model/compensator.h"

#include <utility>

#include "core/data/features.h"

namespace gyrocomp {

Compensation CompensateRecord(const Model& model, const Record& record) {
  // Same arithmetic, in the same order, as StreamingCompensator::Step, so the
  // two agree bit for bit; the batch path only hoists the network calls.
  const std::size_t n = record.size();
  Compensation out;
  out.compensated_bias_hz.resize(n);
  out.predicted_drift_hz.resize(n, 0.0);
  if (n == 0) return out;

  const Normaliser& norm = model.normaliser;
  const std::size_t m = n > kFirstFeatureSample ? n - kFirstFeatureSample : 0;
  Eigen::MatrixXd x(kNumFeatures, static_cast<Eigen::Index>(m));
  double prev_i = norm.NormaliseIntensity(record.intensity_v[0]);
  double prev_di = 0.0;
  for (std::size_t t = 1; t < n; ++t) {
    const double i = norm.NormaliseIntensity(record.intensity_v[t]);
    const double di = i - prev_i;
    if (t >= kFirstFeatureSample) {
      const auto c = static_cast<Eigen::Index>(t - kFirstFeatureSample);
      x(0, c) = i;
      x(1, c) = di;
      x(2, c) = di - prev_di;
    }
    prev_i = i;
    prev_di = di;
  }

  Eigen::MatrixXd still;
  if (model.anchored) {
    still = Eigen::MatrixXd::Zero(kNumFeatures, static_cast<Eigen::Index>(m));
    still.row(0) = x.row(0);
  }
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
  for (const Network& net : model.ensemble) {
    if (model.anchored) {
      sum += net.ForwardBatch(x) - net.ForwardBatch(still);
    } else {
      sum += net.ForwardBatch(x);
    }
  }
  const double members = static_cast<double>(model.ensemble.size());
  const double span_hz = norm.bias_span_hz();

  double drift_hz = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    if (t >= kFirstFeatureSample) {
      const double step = sum[static_cast<Eigen::Index>(t - kFirstFeatureSample)] / members;
      drift_hz += span_hz * step;
    }
    out.predicted_drift_hz[t] = drift_hz;
    out.compensated_bias_hz[t] = record.bias_hz[t] - drift_hz;
  }
  return out;
}

StreamingCompensator::StreamingCompensator(std::shared_ptr<const Model> model)
    : model_(std::move(model)) {}

void StreamingCompensator::StartRecord() {
  index_ = 0;
  prev_i_ = 0.0;
  prev_di_ = 0.0;
  drift_hz_ = 0.0;
}

StreamingCompensator::Output StreamingCompensator::Step(double bias_hz,
                                                        double intensity_v) {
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

}  // namespace gyrocomp
