#include "server/engine/evaluation.h"

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "core/data/preprocess.h"
#include "core/model/compensator.h"

namespace gyrocomp {

absl::StatusOr<Evaluation> EvaluateModel(const Model& model, const std::vector<Record>& records) {
  Evaluation out;
  out.records.reserve(records.size());
  for (std::size_t k = 0; k < records.size(); ++k) {
    const std::string label =
        absl::StrCat("record ", k, " (\"", absl::CHexEscape(records[k].name), "\")");
    absl::StatusOr<Record> pre = Preprocess(records[k], model.preprocess);
    if (!pre.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(label, ": preprocessing failed: ", pre.status().message()));
    }
    const Compensation comp = CompensateRecord(model, *pre);
    if (absl::Status s = ValidateScoreInputs(pre->t_s, pre->bias_hz, comp.compensated_bias_hz, 0.0);
        !s.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(label, " after preprocessing (",
                                                     pre->size(), " samples): ", s.message()));
    }
    out.records.push_back(ScoreCompensation(pre->t_s, pre->bias_hz, comp.compensated_bias_hz, 0.0));
    out.record_names.push_back(records[k].name);
  }
  out.overall = AggregateScores(out.records);
  return out;
}

}  // namespace gyrocomp
