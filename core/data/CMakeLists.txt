gyrocomp_library(gyrocomp_data DEPS absl::status absl::statusor absl::strings)
