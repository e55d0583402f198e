gyrocomp_library(gyrocomp_sim DEPS gyrocomp_data absl::status absl::statusor
                 PRIVATE_DEPS absl::strings)
add_subdirectory(fixtures)  # gyrocomp_fixtures
