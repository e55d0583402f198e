#include "core/train/report_json.h"

#include "core/train/validation_trace_json.h"

namespace gyrocomp {

void AddSelectionJson(nlohmann::json& j, const std::vector<CandidateScore>& candidates,
                      const std::string& selected, const std::string& reason) {
  if (candidates.empty()) return;
  nlohmann::json rows = nlohmann::json::array();
  for (const CandidateScore& c : candidates) {
    rows.push_back({{"recipe", c.recipe},
                    {"heldout_ratio", c.heldout_ratio},
                    {"selection_score", c.selection_score},
                    {"worst_record_ratio", c.worst_record_ratio},
                    {"rejected", c.rejected},
                    {"seconds", c.seconds}});
  }
  j["candidates"] = std::move(rows);
  j["selected"] = selected;
  j["selection_reason"] = reason;
}

std::string FitReportToJson(const FitReport& report, const std::vector<SweepRow>& sweep,
                            int sweep_picked) {
  nlohmann::json j = {
      {"recipe", report.recipe},
      {"layer_sizes", report.layer_sizes},
      {"ensemble_size", report.ensemble_size},
      {"epochs", report.epochs},
      {"train_rmse_hz", report.train_rmse_hz},
      {"validation_rmse_hz", report.validation_rmse_hz},
      {"validation_ratio", report.validation_ratio},
      {"glitches_replaced", report.glitches_replaced},
      {"hops_found", report.hops_found},
      {"modes_tracked", report.modes_tracked},
      {"num_records", report.num_records},
      {"num_samples", report.num_samples},
      {"data_fingerprint", report.data_fingerprint},
  };
  // Only a model with confidence has the keys, so older readers and
  // reports keep their key set.
  if (report.confidence_scale > 0.0) {
    j["confidence_scale"] = report.confidence_scale;
    j["confidence_coverage"] = report.confidence_coverage;
    j["confidence_samples"] = report.confidence_samples;
  }
  if (!report.heldout_basis.empty()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const HeldOutRecordScore& r : report.heldout_records) {
      rows.push_back({{"name", r.name},
                      {"index", r.index},
                      {"num_samples", r.num_samples},
                      {"std_before_hz", r.std_before_hz},
                      {"std_after_hz", r.std_after_hz},
                      {"ratio", r.ratio}});
    }
    j["heldout_basis"] = report.heldout_basis;
    j["heldout_records"] = std::move(rows);
  }
  if (!report.validation_traces.empty()) {
    j["validation_traces"] = ValidationTracesToJson(report.validation_traces);
  }
  AddSelectionJson(j, report.candidates, report.selected, report.selection_reason);
  if (!sweep.empty()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const SweepRow& r : sweep) {
      rows.push_back({{"hidden", r.hidden},
                      {"train_rmse_hz", r.train_rmse_hz},
                      {"test_rmse_hz", r.test_rmse_hz},
                      {"heldout_ratio", r.heldout_ratio}});
    }
    j["sweep"] = std::move(rows);
    j["sweep_picked"] = sweep_picked;
  }
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace gyrocomp
