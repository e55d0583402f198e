#ifndef GYROCOMP_CORE_TRAIN_HOP_FIT_H_
#define GYROCOMP_CORE_TRAIN_HOP_FIT_H_

#include <vector>

#include "core/data/hop_modes.h"
#include "core/data/normaliser.h"
#include "core/data/record.h"

namespace gyrocomp {

struct HopFitOptions {
  // A hop must step the intensity by this many robust noise levels
  // (1.4826 MAD of ΔĪ over the records) to be found at all.
  double noise_multiple = 100.0;
  double settle_ratio = 0.3;  // HopRule::settle_ratio
};

// The hop rule and modes of training records (preprocessed, normalised with
// `normaliser`):
//  1. hops are the steps of at least noise_multiple noise levels that are
//     settled on both sides (HopRule); none found gives a disabled HopModes;
//  2. jump_threshold is half the smallest hop found, so every hop of that
//     size is a candidate and slower large changes are decided one sample
//     late;
//  3. running HopFilter with that rule over each record, the hop states
//     between hops are grouped: states within a quarter of the smallest hop
//     of each other are one mode, at their mean; the group that holds h = 0
//     is the start mode. tolerance is that quarter.
// `hops_found`, when given, receives the number of hops the rule found.
// Deterministic.
HopModes FindHopModes(const std::vector<Record>& records, const Normaliser& normaliser,
                      const HopFitOptions& options = {}, int* hops_found = nullptr);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_HOP_FIT_H_
