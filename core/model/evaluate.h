#ifndef GYROCOMP_CORE_MODEL_EVALUATE_H_
#define GYROCOMP_CORE_MODEL_EVALUATE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/metrics/score.h"
#include "core/model/compensator.h"
#include "core/model/model.h"

namespace gyrocomp {

// One record run through a model and scored.
struct RecordEvaluation {
  std::string name;          // the record's name
  RecordScore score;
  int glitches_replaced = 0;  // by the model's preprocessing
};

struct Evaluation {
  std::vector<RecordEvaluation> records;
  OverallScore overall;
};

// What one record looked like after preprocessing and compensation (for
// plots): the samples scored, with the model's outputs. Every vector has
// the preprocessed record's length.
struct RecordTrace {
  std::vector<double> t_s;
  std::vector<double> bias_hz;
  std::vector<double> compensated_bias_hz;
  std::vector<double> predicted_drift_hz;
};

// Replays the model's preprocessing on each record, compensates it and
// scores it (what `gyrocomp score` and the Evaluate RPC report).
// INVALID_ARGUMENT naming the record and sample for a bad record, one too
// short to score (fewer than 3 samples after preprocessing), or one whose
// median sample period after preprocessing differs from the model's by more
// than kPeriodTolerance (relative).
// With `traces` set, it also receives one RecordTrace per record, in order
// (cleared first; left empty on error).
inline constexpr double kPeriodTolerance = 0.01;
absl::StatusOr<Evaluation> EvaluateModel(const Model& model, const std::vector<Record>& records,
                                         std::vector<RecordTrace>* traces = nullptr);

// Scores an already-preprocessed record against its compensation, with the
// model's sample period.
RecordScore ScoreRecord(const Model& model, const Record& record,
                        const Compensation& compensation);

}  // namespace gyrocomp

#endif  // GYROCOMP_CORE_MODEL_EVALUATE_H_
