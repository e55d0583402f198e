#include "server/engine/report_json.h"

#include "nlohmann/json.hpp"

namespace gyrocomp {

std::string FitReportToJson(const FitReport& report) {
  const nlohmann::json j = {
      {"recipe", report.recipe},
      {"layer_sizes", report.layer_sizes},
      {"ensemble_size", report.ensemble_size},
      {"epochs", report.epochs},
      {"train_rmse_hz", report.train_rmse_hz},
      {"validation_rmse_hz", report.validation_rmse_hz},
      {"validation_ratio", report.validation_ratio},
      {"glitches_replaced", report.glitches_replaced},
      {"num_records", report.num_records},
      {"num_samples", report.num_samples},
      {"data_fingerprint", report.data_fingerprint},
  };
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace gyrocomp
