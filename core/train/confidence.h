#ifndef GYROCOMP_CORE_TRAIN_CONFIDENCE_H_
#define GYROCOMP_CORE_TRAIN_CONFIDENCE_H_

#include <span>
#include <vector>

#include "core/data/record.h"
#include "core/live/evaluate.h"
#include "core/model/model.h"

namespace gyrocomp {

// The confidence of an answer (docs/METHOD.md "Confidence") is
//   sigma(t) = scale * s(t),
// s(t) the spread (sample std) of the ensemble members' own drift sums and
// `scale` fitted here on held-out records, so that sigma is the 1-sigma of
// the predicted drift's error: the error actually made on a held-out record
// is estimated from its compensated bias c as
//   e(t) = mean(c over the w samples ending at t) - mean(c over its first w),
// the drift error accumulated since the record's start (the means take the
// white noise down by sqrt(w)); `scale` is the quantile of |e(t)| / s(t)
// over t >= 2w - 1 of all the records at the level CrossValidatedLevel
// (confidence_level.h) gives for a target of 68.27 %: the level at which a
// scale fitted on all records but one covers 68.27 % of that one, on mean
// over the records. So about 68 % of a fresh record's errors fall within
// +-sigma, and at least 68 % of the held-out ones.
inline constexpr int kConfidenceWindow = 100;  // w, samples
inline constexpr double kOneSigmaCoverage = 0.6827;
inline constexpr double kMaxCalibrationLevel = 0.95;

struct ConfidenceCalibration {
  double scale = 0.0;     // 0: not enough held-out samples (no confidence)
  double coverage = 0.0;  // share of held-out |e| <= scale * s
  long samples = 0;       // held-out samples the scale was fitted on
  double level = 0.0;     // the quantile level the scale was taken at
};

// One held-out record: its compensated bias and the members' spread after
// each sample, in the same units, the same length.
struct HeldOutTrace {
  std::span<const double> compensated;
  std::span<const double> spread;
};

// The drift-error estimate e(t) of a compensated series, for
// t >= 2w - 1 (empty for a shorter series): out[t - (2w - 1)].
std::vector<double> DriftErrorEstimate(std::span<const double> compensated);

// Fits `scale` on the traces. Needs at least kMinCalibrationSamples samples
// with t >= 2w - 1; otherwise scale 0.
inline constexpr long kMinCalibrationSamples = 200;
ConfidenceCalibration CalibrateConfidence(const std::vector<HeldOutTrace>& traces);

// Share of the traces' samples t >= 2w - 1 with |e(t)| <= sigma(t), where
// sigma is given per sample in `traces[r].spread` (already scaled): how well
// a confidence covers the errors on records it was not fitted on.
double ConfidenceCoverage(const std::vector<HeldOutTrace>& traces);

// The same two on the live path (core/live/live_score.h RunLive) of `model`
// over `records`, from its compensated bias and its answers' sigma:
// CalibrateOnLivePath fits the scale of the model's spread (the model at
// scale 1; REQUIRES: at least 2 members), LiveConfidenceCoverage measures
// how the model's own sigma covers the records (0 for a model without
// confidence).
ConfidenceCalibration CalibrateOnLivePath(const Model& model, const std::vector<Record>& records);

// CalibrateConfidence on records that have already run through the live
// path at confidence scale 1 (LeaveOneOutLive's runs: each record
// compensated by the model solved without it).
ConfidenceCalibration CalibrateOnHeldOutRuns(const std::vector<RecordTrace>& runs);
double LiveConfidenceCoverage(const Model& model, const std::vector<Record>& records);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_CONFIDENCE_H_
