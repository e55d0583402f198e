#include "core/data/hop_filter.h"

#include <cmath>

#include "core/data/features.h"

namespace gyrocomp {

void HopFilter::Reset() { *this = HopFilter(rule_); }

HopSample HopFilter::Emit(long t, double u) {
  const double du = u - prev_u_;
  HopSample s{t, u, du, du - prev_du_, h_};
  prev_u_ = u;
  prev_du_ = du;
  return s;
}

int HopFilter::Push(double intensity, HopSample out[2]) {
  const long t = index_++;
  int emitted = 0;
  if (t == 0) {
    prev_i_ = intensity;
    prev_u_ = intensity;
    prev_du_ = 0.0;
    return 0;
  }
  const double d = intensity - prev_i_;
  const double before = prev_d_;
  prev_i_ = intensity;
  prev_d_ = d;
  if (pending_) {
    pending_ = false;
    if (std::fabs(d) < rule_.settle_ratio * std::fabs(pending_step_)) h_ += pending_step_;
    out[emitted++] = Emit(t - 1, pending_i_ - h_);
  }
  if (t >= kFirstFeatureSample && std::fabs(d) >= rule_.jump_threshold &&
      std::fabs(before) < rule_.settle_ratio * std::fabs(d)) {
    pending_ = true;
    pending_step_ = d;
    pending_i_ = intensity;
    return emitted;
  }
  if (t < kFirstFeatureSample) {
    Emit(t, intensity - h_);  // state only: sample 1 has no Δ²
    return emitted;
  }
  out[emitted++] = Emit(t, intensity - h_);
  return emitted;
}

}  // namespace gyrocomp
