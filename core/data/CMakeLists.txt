gyrocomp_library(gyrocomp_data DEPS gyrocomp_base absl::status absl::statusor absl::strings)
