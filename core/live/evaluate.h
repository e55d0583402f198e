#ifndef GYROCOMP_CORE_LIVE_EVALUATE_H_
#define GYROCOMP_CORE_LIVE_EVALUATE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/live/live_score.h"
#include "core/metrics/score.h"
#include "core/model/model.h"

namespace gyrocomp {

// One record run through a model and scored.
struct RecordEvaluation {
  std::string name;  // the record's name
  RecordScore score;
  // Samples changed on the way: intensity samples the live path bridged
  // (glitches and stuck runs) plus bias samples the scoring deglitch
  // replaced (or, with offline_hampel, the Hampel filter's replacements).
  int glitches_replaced = 0;
  std::int64_t bias_deglitched = 0;  // by the scoring deglitch
  LiveCounts live;                   // what the live path did
};

struct Evaluation {
  std::vector<RecordEvaluation> records;
  OverallScore overall;
};

// What one record looked like through the live path (for plots): the
// samples scored, with the stream's outputs. Every vector has the (averaged)
// record's length.
struct RecordTrace {
  std::vector<double> t_s;
  std::vector<double> bias_hz;
  std::vector<double> compensated_bias_hz;
  std::vector<double> predicted_drift_hz;
  // The answers' confidence, Hz; empty for a model without confidence.
  std::vector<double> drift_sigma_hz;
};

struct EvaluateOptions {
  // The old centred Hampel filter (the model's preprocess options, 15
  // samples of look-ahead) on the raw record before the live path: an
  // offline-only comparison, never what a stream does. Default off.
  bool offline_hampel = false;
};

// Runs each record through the live path exactly as a Compensate stream
// does (RunLive on the raw record; only a model trained on block-averaged
// samples gets the record block-averaged first, as its client would) and
// scores the stream's output (ScoreLiveRun: the causal scoring deglitch,
// counted). What `gyrocomp score` and the Evaluate RPC report.
// INVALID_ARGUMENT naming the record and sample for a bad record, one too
// short to score (fewer than 3 samples after averaging), or one whose
// median sample period differs from the model's by more than
// kPeriodTolerance (relative).
// With `traces` set, it also receives one RecordTrace per record, in order
// (cleared first; left empty on error).
inline constexpr double kPeriodTolerance = 0.01;
absl::StatusOr<Evaluation> EvaluateModel(const Model& model, const std::vector<Record>& records,
                                         const EvaluateOptions& options = {},
                                         std::vector<RecordTrace>* traces = nullptr);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_LIVE_EVALUATE_H_
