#ifndef GYROCOMP_CORE_LIVE_LIVE_SCORE_H_
#define GYROCOMP_CORE_LIVE_LIVE_SCORE_H_

#include <cstdint>
#include <vector>

#include "core/data/record.h"
#include "core/live/live_compensator.h"
#include "core/metrics/score.h"
#include "core/model/compensator.h"
#include "core/model/model.h"

namespace gyrocomp {

// One whole record through the live path (LiveCompensator fed the record
// in one StepBatch): what a Compensate stream answers for it, bit for bit.
struct LiveRun {
  Compensation compensation;
  std::vector<std::uint32_t> flags;  // core/live/sample_flags.h
  // The answers' confidence, Hz (LiveCompensator::StepBatch); empty for a
  // model without confidence.
  std::vector<double> drift_sigma_hz;
  LiveCounts counts;
};
// REQUIRES: the record is valid (ValidateRecord). `log`, when given,
// receives what the run fed the model (LiveDecisionLog).
LiveRun RunLive(const Model& model, const Record& record, const LiveOptions& options = {},
                LiveDecisionLog* log = nullptr);

// The bias deglitch used only for scoring: a bias spike is not drift, so it
// would count against every model alike. The same causal SpikeGuard as the
// live intensity guard (stuck bridging off: the bias is quantised and
// repeats by chance) runs over the compensated series c (where drift no
// longer hides a spike); its corrections delta_t = c_t - c'_t are taken off
// both series:
//   scored before_t = b_t - delta_t,   scored after_t = c'_t.
struct ScoringSeries {
  std::vector<double> bias_hz;
  std::vector<double> compensated_bias_hz;
  std::int64_t bias_replaced = 0;  // samples the deglitch changed
};
ScoringSeries DeglitchForScoring(const std::vector<double>& bias_hz,
                                 const std::vector<double>& compensated_bias_hz);

// The guard options DeglitchForScoring uses.
SpikeGuardOptions ScoringGuardOptions();

// Scores a record from its live run: ScoreCompensation on the
// DeglitchForScoring series at the model's period. *bias_replaced, when
// given, receives the deglitched count.
RecordScore ScoreLiveRun(const Model& model, const Record& record, const LiveRun& run,
                         std::int64_t* bias_replaced = nullptr);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_LIVE_LIVE_SCORE_H_
