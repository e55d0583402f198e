gyrocomp_library(gyrocomp_live DEPS gyrocomp_model gyrocomp_data gyrocomp_metrics absl::status absl::statusor absl::strings)
