#ifndef GYROCOMP_CORE_TRAIN_FAMILY_SELECT_H_
#define GYROCOMP_CORE_TRAIN_FAMILY_SELECT_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/train/fit.h"
#include "core/train/recipe.h"

namespace gyrocomp {

// A default that adapts to the gyro: fits every spec of recipe.candidates
// (RecipeFromSpec, with recipe.seed) on all the records and stores the one
// that did best on records it was not fitted on.
//
// Held-out scores are leave-one-record-out on the live path: each training
// record, raw, is compensated exactly as EvaluateModel (a Compensate
// stream, then the scoring deglitch) does it, by the candidate fitted
// without that record.
//  - A candidate whose fit holds records out whole (the output-error start:
//    the output layer solved without each record in closed form,
//    LeaveOneOutLive) reports these scores itself. Its fixed hidden layers,
//    normaliser and hop modes were drawn with every record.
//  - Any other candidate is refitted once per record without it (one
//    record alone: its own report's held-out scores).
// A candidate's selection score is the root mean square of its records'
// held-out ratios (each record counts the same, whatever its raw spread:
// a mode-hop hour is not drowned by a current-step hour ten times wider).
// A candidate is rejected when its pooled held-out ratio or its score is
// >= 1 (worse than no compensation) or not finite. The stored model is the
// lowest score among the candidates not rejected, ties to the earlier one;
// when every candidate is rejected, the lowest score, and the reason says
// so. Nothing but `records` is read.
//
// The result is the winner's fit, with model.recipe and report.recipe set
// to recipe.name and FitReport::candidates, selected and selection_reason
// filled. Errors as Fit() for any candidate; INVALID_ARGUMENT for a
// candidate spec that does not parse or itself selects families.
absl::StatusOr<FitResult> FitFamilies(const std::string& serial, const std::vector<Record>& records,
                                      const Recipe& recipe, const FitHooks& hooks = {});

// The index of the candidate FitFamilies stores: the lowest
// selection_score among those not rejected, ties to the earlier one; when
// all are rejected, the lowest score; a NaN score never beats a number.
// REQUIRES: candidates is not empty.
std::size_t PickCandidate(const std::vector<CandidateScore>& candidates);

// The root mean square of the records' ratios; 0 for none.
double SelectionScore(const std::vector<HeldOutRecordScore>& records);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_FAMILY_SELECT_H_
