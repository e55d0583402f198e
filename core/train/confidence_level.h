#ifndef GYROCOMP_CORE_TRAIN_CONFIDENCE_LEVEL_H_
#define GYROCOMP_CORE_TRAIN_CONFIDENCE_LEVEL_H_

#include <vector>

namespace gyrocomp {

// The quantile level a confidence scale is taken at, cross-validated over
// records so that the scale covers `target` of a record it was not fitted
// on, not only of those it was.
//
// A scale fitted as the target-quantile of the pooled ratios |e| / s covers
// exactly `target` of the records it was fitted on, and less of a fresh
// one whenever the records differ from each other: each record's ratios
// shape the quantile they are then measured against. So the level p is the
// smallest in [target, max_level] for which
//   mean over records r of  share of r's ratios <= Q_p(ratios of all records but r)
// is at least `target`, Q_p the pooled p-quantile (rank ceil(p n) - 1 of
// n values). Records alike give p = target; a p that does not reach the
// target by max_level gives max_level.
//
// `ratios[r]` are record r's ratios, sorted ascending (+inf allowed).
// Records with no ratios take no part; with fewer than two such records,
// `target`. The search bisects p to 1e-6 and costs
// O(records * log^2 samples) per step.
double CrossValidatedLevel(const std::vector<std::vector<double>>& ratios, double target,
                           double max_level);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_CONFIDENCE_LEVEL_H_
