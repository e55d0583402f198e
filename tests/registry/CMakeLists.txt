# SQLiteCpp / libpq: some tests inspect or tamper with the store directly.
# The suite is parameterised over both backends. The SQLite cases run one
# process each; the PostgreSQL cases run in one process (ctest name
# registry_postgres_tests) so that they share one cluster started by hand.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
gyrocomp_test_sources(srcs)  # all of them, unless GYROCOMP_TEST_SUITES
add_executable(registry_tests ${srcs})
target_link_libraries(registry_tests PRIVATE gyrocomp_registry gyrocomp_registry_migrate SQLiteCpp
  PkgConfig::LIBPQ absl::strings absl::str_format Threads::Threads
  gyrocomp_testutil GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_options(registry_tests PRIVATE ${GYROCOMP_WARNINGS})
# postgres_migrate_cli_test runs the command itself.
target_compile_definitions(registry_tests PRIVATE
  GYROCOMP_MIGRATE_PATH="$<TARGET_FILE:gyrocomp-registry-migrate>")
add_dependencies(registry_tests gyrocomp-registry-migrate)
gtest_discover_tests(registry_tests DISCOVERY_TIMEOUT 60
  TEST_FILTER "-*/Postgres:Postgres*")
add_test(NAME registry_postgres_tests
  COMMAND registry_tests "--gtest_filter=*/Postgres:Postgres*")
