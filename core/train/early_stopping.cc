#include "core/train/early_stopping.h"

#include "core/nn/derivatives.h"

namespace gyrocomp {

EarlyStopping::EarlyStopping(const Dataset* validation, int max_fail)
    : validation_(validation != nullptr && !validation->empty() ? validation : nullptr),
      max_fail_(max_fail) {}

void EarlyStopping::Observe(int epoch, const Network& net, double train_perf, bool params_changed) {
  if (has_validation() && (params_changed || !observed_)) {
    validation_perf_ = MeanSquaredError(net, validation_->x, validation_->y);
  }
  if (!observed_) {
    observed_ = true;
    best_params_ = net.params();
    best_epoch_ = epoch;
    best_train_perf_ = train_perf;
    best_validation_perf_ = validation_perf_;
    return;
  }
  const bool improved =
      has_validation() ? validation_perf_ < best_validation_perf_ : train_perf < best_train_perf_;
  if (improved) {
    best_params_ = net.params();
    best_epoch_ = epoch;
    best_train_perf_ = train_perf;
    best_validation_perf_ = validation_perf_;
    failures_ = 0;
  } else if (has_validation() && validation_perf_ > best_validation_perf_) {
    ++failures_;
  }
}

}  // namespace gyrocomp
