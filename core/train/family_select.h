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
// A candidate's selection score is the geometric mean of its records'
// held-out ratios (the mean of their logs: every record counts the same,
// whatever its raw spread, and no one record decides it). A candidate is
// rejected when its pooled held-out ratio or its score is >= 1 (worse than
// no compensation) or not finite. The first candidate is the default: it is
// stored unless it is rejected, or another candidate not rejected beats it
// on the same records by more than the held-out noise (BeatsDefault: the
// mean of the per-record log-ratio differences is below zero by more than
// its standard error); of several that do, the lowest score. A rejected
// default gives way to the lowest score not rejected; when every candidate
// is rejected, the lowest score is stored, and the reason says so. Nothing
// but `records` is read.
//
// The result is the winner's fit, with model.recipe and report.recipe set
// to recipe.name and FitReport::candidates, selected and selection_reason
// filled. Errors as Fit() for any candidate; INVALID_ARGUMENT for a
// candidate spec that does not parse or itself selects families.
absl::StatusOr<FitResult> FitFamilies(const std::string& serial, const std::vector<Record>& records,
                                      const Recipe& recipe, const FitHooks& hooks = {});

// One candidate's scores and the per-record held-out scores behind them.
struct CandidateHeldOut {
  CandidateScore score;
  std::vector<HeldOutRecordScore> records;
};

// A paired comparison of two candidates on the same held-out records:
// d_r = log(ratio of `other`) - log(ratio of `base`) per record r.
struct PairedComparison {
  int records = 0;            // pairs compared (0: not the same records)
  double mean_log_diff = 0;   // mean of d_r (< 0: `other` is better)
  double standard_error = 0;  // sample std of d_r / sqrt(records)
};

// The comparison of `other` against `base`; records 0 (no evidence) when
// the two lists do not hold the same records in the same order.
PairedComparison ComparePaired(const std::vector<HeldOutRecordScore>& base,
                               const std::vector<HeldOutRecordScore>& other);

// Whether the comparison is evidence against the default: at least two
// records and mean_log_diff + standard_error < 0 (the one-standard-error
// rule); false for NaN.
bool BeatsDefault(const PairedComparison& c);

// The index of the candidate FitFamilies stores (the rule in FitFamilies'
// comment; candidates[0] is the default, ties go to the earlier candidate,
// a NaN score never beats a number).
// REQUIRES: candidates is not empty.
std::size_t PickCandidate(const std::vector<CandidateHeldOut>& candidates);

// The geometric mean of the records' ratios; 0 for none, NaN when a ratio
// is not a positive number.
double SelectionScore(const std::vector<HeldOutRecordScore>& records);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_FAMILY_SELECT_H_
