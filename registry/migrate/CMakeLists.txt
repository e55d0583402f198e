# gyrocomp_registry_migrate: SQLite -> PostgreSQL registry copy and back, and its
# command gyrocomp-registry-migrate.
gyrocomp_library(gyrocomp_registry_migrate
  DEPS absl::status absl::statusor
  PRIVATE_DEPS gyrocomp_registry SQLiteCpp PkgConfig::LIBPQ OpenSSL::Crypto
               absl::strings)
add_executable(gyrocomp-registry-migrate gyrocomp_registry_migrate_main.cc)
target_link_libraries(gyrocomp-registry-migrate PRIVATE
  gyrocomp_registry_migrate gyrocomp_registry CLI11::CLI11)
target_include_directories(gyrocomp-registry-migrate PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp-registry-migrate PRIVATE ${GYROCOMP_WARNINGS})
