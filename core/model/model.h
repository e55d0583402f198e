#ifndef GYROCOMP_CORE_MODEL_MODEL_H_
#define GYROCOMP_CORE_MODEL_MODEL_H_

#include <string>
#include <vector>

#include "core/data/hop_modes.h"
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
  std::string serial;            // gyro serial the model belongs to
  std::string recipe;            // recipe name that trained it
  PreprocessOptions preprocess;  // replayed before scoring
  double sample_period_s = 1.0;  // sample period after preprocessing
  Normaliser normaliser;
  std::vector<Network> ensemble;  // at least one member
  bool anchored = false;          // see above
  // Mode-hop tracking (core/data/hop_filter.h): the features are taken of
  // the de-hopped intensity u, and while the gyro is in mode m of
  // hops.levels its drift carries the level mode_offset[m] + mode_slope[m] u
  // (normalised bias units). Disabled: the plain features of Ī.
  HopModes hops;
  std::vector<double> mode_offset;
  std::vector<double> mode_slope;
  // Confidence (core/train/confidence.h): the 1-sigma of the predicted
  // drift's error is confidence_scale times the spread (sample std) of the
  // members' own drift sums, the scale calibrated on held-out records at
  // training time. 0: the model gives no confidence (one member, or trained
  // before confidence existed).
  double confidence_scale = 0.0;

  bool has_confidence() const { return confidence_scale > 0.0 && ensemble.size() >= 2; }

  // The mode level of a decided sample (0 in the start mode). Does not
  // allocate.
  double ModeLevel(const HopSample& s) const {
    const int m = hops.ModeOf(s.h);
    if (m < 0) return 0.0;
    const auto k = static_cast<std::size_t>(m);
    return mode_offset[k] + mode_slope[k] * s.u;
  }

  // Mean member output for one feature vector; each member's own output
  // goes to member_steps[k] when it is not null (ensemble.size() values).
  // Does not allocate.
  double PredictStep(const double features[3], double* member_steps = nullptr) const {
    const double still[3] = {features[0], 0.0, 0.0};
    double sum = 0.0;
    for (std::size_t k = 0; k < ensemble.size(); ++k) {
      double y = ensemble[k].Forward({features, 3});
      if (anchored) y -= ensemble[k].Forward({still, 3});
      if (member_steps != nullptr) member_steps[k] = y;
      sum += y;
    }
    return sum / static_cast<double>(ensemble.size());
  }
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_MODEL_H_
