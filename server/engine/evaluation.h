#ifndef GYROCOMP_SERVER_ENGINE_EVALUATION_H_
#define GYROCOMP_SERVER_ENGINE_EVALUATION_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/data/record.h"
#include "core/metrics/score.h"
#include "core/model/model.h"

namespace gyrocomp {

// A model scored on records: each record is preprocessed with the model's
// stored preprocessing, compensated over the whole record
// (CompensateRecord) and scored (ScoreCompensation, sample period estimated
// from t_s); the overall figures pool the records (AggregateScores).
struct Evaluation {
  std::vector<std::string> record_names;
  std::vector<RecordScore> records;
  OverallScore overall;
};

// INVALID_ARGUMENT naming the record when a record is too short to score
// after preprocessing (fewer than 3 samples) or preprocessing fails.
absl::StatusOr<Evaluation> EvaluateModel(const Model& model, const std::vector<Record>& records);

}  // namespace gyrocomp

#endif  // GYROCOMP_SERVER_ENGINE_EVALUATION_H_
