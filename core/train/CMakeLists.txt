gyrocomp_library(gyrocomp_train DEPS gyrocomp_data gyrocomp_nn gyrocomp_metrics gyrocomp_model absl::status absl::statusor)
