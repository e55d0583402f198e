#ifndef GYROCOMP_SIM_FLICKER_H_
#define GYROCOMP_SIM_FLICKER_H_

#include <array>

#include "sim/rng.h"

namespace gyrocomp::sim {

// Flicker (1/f) noise as a sum of Ornstein-Uhlenbeck processes whose time
// constants are spaced half a decade apart, τ_j = 10^{1 + j/2} s for
// j = 0..kPoles-1 (10 s to 1e5 s), each with the same stationary std
// pole_std. Equal variance per half decade is a power spectral density
// within a fraction of a dB of h/f between 1/(2π 1e5 s) and 1/(2π 10 s);
// below 10 s the white noise dominates anyway. Each pole starts from its
// stationary distribution, so a record begins anywhere on the wander.
//
// Exact OU step per pole: w' = a w + pole_std sqrt(1 - a²) ξ, a = e^{-dt/τ}.
// Not thread-safe; one per record.
class FlickerNoise {
 public:
  static constexpr int kPoles = 9;

  // REQUIRES: sample_period_s > 0, pole_std >= 0.
  FlickerNoise(double pole_std, double sample_period_s, Rng& rng);

  // The value at the current sample; then advances by one period.
  double Next(Rng& rng);

 private:
  std::array<double, kPoles> state_{};
  std::array<double, kPoles> decay_{};
  std::array<double, kPoles> innovation_{};
};

}  // namespace gyrocomp::sim

#endif  // GYROCOMP_SIM_FLICKER_H_
