#ifndef GYROCOMP_BENCH_SYNTHETIC_DATASET_H_
#define GYROCOMP_BENCH_SYNTHETIC_DATASET_H_

// The training benchmarks' data set: N samples of a smooth 3-input target
// with uniform noise, so the best any model can reach (the noise floor) is
// known exactly. train_bench trains on it and the peers (bench/peers/) get
// the same samples through gyrocomp-peer-data.

#include <cmath>

#include "core/nn/uniform_random.h"
#include "core/train/dataset.h"

namespace gyrocomp::bench {

inline constexpr Eigen::Index kSyntheticSamples = 10000;
// Uniform noise of half-width 0.03: variance 0.03^2 / 3.
inline constexpr double kSyntheticNoise = 0.03;
inline constexpr double kSyntheticNoiseVariance = kSyntheticNoise * kSyntheticNoise / 3.0;

// x ~ U(-1, 1)^3 and y = 0.5 sin(2 x0) + 0.3 x1 x2 + noise, from a
// generator seeded with 1 (the same samples on every platform).
inline Dataset SyntheticDataset(Eigen::Index samples = kSyntheticSamples) {
  SplitMix64 random(1);
  Dataset d{Eigen::MatrixXd(3, samples), Eigen::VectorXd(samples)};
  for (Eigen::Index i = 0; i < samples; ++i) {
    for (int k = 0; k < 3; ++k) d.x(k, i) = random.NextSymmetricUnit();
    d.y[i] = 0.5 * std::sin(2.0 * d.x(0, i)) + 0.3 * d.x(1, i) * d.x(2, i) +
             kSyntheticNoise * random.NextSymmetricUnit();
  }
  return d;
}

}  // namespace gyrocomp::bench

#endif  // GYROCOMP_BENCH_SYNTHETIC_DATASET_H_
