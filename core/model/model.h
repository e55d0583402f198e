#ifndef GYROCOMP_CORE_MODEL_MODEL_H_
#define GYROCOMP_CORE_MODEL_MODEL_H_

#include <string>
#include <vector>

#include "core/data/normaliser.h"
#include "core/data/preprocess.h"
#include "core/nn/network.h"

namespace gyrocomp {

// A trained per-gyro compensation model: everything needed to turn measured
// (bias, intensity) into compensated bias, and nothing about where it is
// stored. Immutable once built; share as std::shared_ptr<const Model>.
//
// The predicted normalised bias step is the mean of the ensemble members'
// outputs on [Ī_t, ΔĪ_t, Δ²Ī_t]; a single network is an ensemble of one,
// linear regression is a {3, 1} network.
//
// An anchored model predicts f(Ī, ΔĪ, Δ²Ī) - f(Ī, 0, 0) per member: no bias
// step while the intensity holds still. Intensity is the proxy for the
// environment, so a still intensity means a still environment; without the
// anchor, any non-zero f(Ī, 0, 0) integrates into a ramp that grows with
// record length (docs/METHOD.md).
struct Model {
  std::string serial;                  // gyro serial the model belongs to
  std::string recipe;                  // recipe name that trained it
  PreprocessOptions preprocess;        // replayed before scoring
  double sample_period_s = 1.0;        // sample period after preprocessing
  Normaliser normaliser;
  std::vector<Network> ensemble;       // at least one member
  bool anchored = false;               // see above

  // Mean member output for one feature vector. Does not allocate.
  double PredictStep(const double features[3]) const {
    const double still[3] = {features[0], 0.0, 0.0};
    double sum = 0.0;
    for (const Network& net : ensemble) {
      double y = net.Forward({features, 3});
      if (anchored) y -= net.Forward({still, 3});
      sum += y;
    }
    return sum / static_cast<double>(ensemble.size());
  }
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_MODEL_H_
