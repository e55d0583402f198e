gyrocomp_library(gyrocomp_registry
  DEPS absl::status absl::statusor absl::time
  PRIVATE_DEPS SQLiteCpp absl::strings absl::str_format)
