#ifndef GYROCOMP_CORE_DATA_HOP_MODES_H_
#define GYROCOMP_CORE_DATA_HOP_MODES_H_

#include <vector>

#include "core/data/hop_filter.h"

namespace gyrocomp {

// The longitudinal modes a gyro was seen in, as hop states h (hop_filter.h)
// relative to the mode a record starts in, and the rule that finds the hops.
// Found on training records by FindHopModes() (core/train/hop_fit.h).
struct HopModes {
  HopRule rule;
  // |h - level| <= tolerance puts the gyro in that mode.
  double tolerance = 0.0;
  // Hop states of the modes other than the start mode (h = 0), ascending.
  std::vector<double> levels;

  bool enabled() const { return rule.enabled() && !levels.empty(); }

  // Index into `levels` of the mode at hop state h, or -1 for the start
  // mode and for a state no training record reached (which is then treated
  // as the start mode).
  int ModeOf(double h) const {
    int best = -1;
    double best_distance = tolerance;
    for (int m = 0; m < static_cast<int>(levels.size()); ++m) {
      const double distance = h > levels[m] ? h - levels[m] : levels[m] - h;
      if (distance <= best_distance) {
        best = m;
        best_distance = distance;
      }
    }
    return best;
  }

  // Whether hop state h is a mode the training records reached: the start
  // mode (|h| <= tolerance) or one of `levels`.
  bool Known(double h) const { return (h < 0.0 ? -h : h) <= tolerance || ModeOf(h) >= 0; }
};

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_DATA_HOP_MODES_H_
