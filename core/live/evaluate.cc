#include "core/live/evaluate.h"

#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/base/status_macros.h"
#include "core/data/preprocess.h"
#include "core/data/record.h"

namespace gyrocomp {

absl::StatusOr<Evaluation> EvaluateModel(const Model& model, const std::vector<Record>& records,
                                         const EvaluateOptions& options,
                                         std::vector<RecordTrace>* traces) {
  if (traces != nullptr) traces->clear();
  std::vector<RecordTrace> kept;
  Evaluation out;
  std::vector<RecordScore> scores;
  PreprocessOptions offline;
  offline.deglitch = options.offline_hampel;
  offline.hampel_half_window = model.preprocess.hampel_half_window;
  offline.hampel_threshold = model.preprocess.hampel_threshold;
  offline.average_factor = model.preprocess.average_factor;
  for (const Record& raw : records) {
    GYRO_RETURN_IF_ERROR(ValidateRecord(raw, 3));
    PreprocessReport report;
    GYRO_ASSIGN_OR_RETURN(Record rec, Preprocess(raw, offline, &report));
    if (rec.size() < 3) {
      return absl::InvalidArgumentError(
          absl::StrCat("record '", raw.name, "': ", rec.size(),
                       " samples after averaging, at least 3 are needed to score"));
    }
    // The features are differences per sample: at another period the model
    // would compensate wrongly without any error.
    const double period = MedianSamplePeriod(rec);
    if (std::fabs(period - model.sample_period_s) > kPeriodTolerance * model.sample_period_s) {
      return absl::InvalidArgumentError(absl::StrCat(
          "record '", raw.name, "': sample period ", period, " s after averaging, but model ",
          model.serial, " was trained at ", model.sample_period_s,
          " s; resample the record or train a model at this period"));
    }
    LiveRun run = RunLive(model, rec);
    RecordEvaluation ev;
    ev.name = raw.name;
    ev.score = ScoreLiveRun(model, rec, run, &ev.bias_deglitched);
    ev.live = run.counts;
    ev.glitches_replaced =
        static_cast<int>(report.bias_replaced + report.intensity_replaced +
                         run.counts.glitch_samples + run.counts.stuck_samples + ev.bias_deglitched);
    scores.push_back(ev.score);
    out.records.push_back(std::move(ev));
    if (traces != nullptr) {
      kept.push_back(
          RecordTrace{.t_s = std::move(rec.t_s),
                      .bias_hz = std::move(rec.bias_hz),
                      .compensated_bias_hz = std::move(run.compensation.compensated_bias_hz),
                      .predicted_drift_hz = std::move(run.compensation.predicted_drift_hz),
                      .drift_sigma_hz = std::move(run.drift_sigma_hz)});
    }
  }
  out.overall = AggregateScores(scores);
  if (traces != nullptr) *traces = std::move(kept);
  return out;
}

}  // namespace gyrocomp
