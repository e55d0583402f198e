gyrocomp_library(gyrocomp_metrics DEPS absl::status absl::statusor nlohmann_json::nlohmann_json)
