#include "sim/flicker.h"

#include <cmath>

namespace gyrocomp::sim {

FlickerNoise::FlickerNoise(double pole_std, double sample_period_s, Rng& rng) {
  for (int j = 0; j < kPoles; ++j) {
    const double tau_s = std::pow(10.0, 1.0 + 0.5 * j);
    decay_[j] = std::exp(-sample_period_s / tau_s);
    innovation_[j] = pole_std * std::sqrt(1.0 - decay_[j] * decay_[j]);
    state_[j] = pole_std * rng.Normal();
  }
}

double FlickerNoise::Next(Rng& rng) {
  double sum = 0.0;
  for (int j = 0; j < kPoles; ++j) {
    sum += state_[j];
    state_[j] = decay_[j] * state_[j] + innovation_[j] * rng.Normal();
  }
  return sum;
}

}  // namespace gyrocomp::sim
