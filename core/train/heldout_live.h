#ifndef GYROCOMP_CORE_TRAIN_HELDOUT_LIVE_H_
#define GYROCOMP_CORE_TRAIN_HELDOUT_LIVE_H_

#include <vector>

#include "Eigen/Core"
#include "core/data/record.h"
#include "core/live/evaluate.h"
#include "core/model/model.h"
#include "core/train/fit.h"
#include "core/train/validation_trace.h"

namespace gyrocomp {

// The mean of the members' mode coefficients (OutputErrorMember layout:
// per mode of model.hops.levels its [offset, slope]) as the model's mode
// terms; all zero when hop tracking is off. The model predicts the members'
// mean, and the terms are linear.
void SetModeTerms(const std::vector<const Eigen::VectorXd*>& member_coefficients, Model& model);

// Leave-one-record-out on the live path. For every training record q, the
// model it would have got without it, with nothing else changed (the
// members' fixed hidden layers, the normaliser, the hop modes): member m's
// output layer and mode terms set from held_out_theta[m][q]
// (output_error_start.h). That model then compensates the raw record
// raw[q] exactly as EvaluateModel does (the code a Compensate stream runs,
// with the scoring deglitch), and the record's score is returned, in
// order. A record EvaluateModel refuses (a sample period other than the
// model's) is scored on fallback[q], the preprocessed record, through
// RunLive. REQUIRES: every held_out_theta[m] has raw.size() entries and
// fallback has raw.size() records. With `traces` set, it also receives the
// records' ValidationTraces from those runs (KeepValidationTrace); with
// `runs` set, every record's run, in order, its drift_sigma_hz at
// confidence scale 1 (the members' spread; empty with fewer than 2
// members): what the confidence is calibrated on.
std::vector<HeldOutRecordScore> LeaveOneOutLive(
    const Model& model, const std::vector<const std::vector<Eigen::VectorXd>*>& held_out_theta,
    const std::vector<const Record*>& raw, const std::vector<Record>& fallback,
    std::vector<ValidationTrace>* traces = nullptr, std::vector<RecordTrace>* runs = nullptr);

// The degrees-of-freedom weighted pool of the records' std ratios
// (weights num_samples - 1), as FitReport::validation_ratio pools them.
double PooledHeldOutRatio(const std::vector<HeldOutRecordScore>& records);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_TRAIN_HELDOUT_LIVE_H_
