find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
gyrocomp_library(gyrocomp_registry UNITY
  DEPS gyrocomp_base gyrocomp_metrics absl::status absl::statusor absl::time
  PRIVATE_DEPS SQLiteCpp PkgConfig::LIBPQ absl::strings absl::str_format)
add_subdirectory(migrate)  # gyrocomp_registry_migrate
