gyrocomp_library(gyrocomp_train UNITY DEPS gyrocomp_data gyrocomp_nn gyrocomp_metrics gyrocomp_model gyrocomp_live absl::status absl::statusor
  nlohmann_json::nlohmann_json)
