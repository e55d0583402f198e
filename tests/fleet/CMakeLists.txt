# Scale-out: three gyrocomp-server replicas on one PostgreSQL registry
# (tests/fleet). One ctest entry: the binary starts its own cluster.
if(NOT TARGET client_remote_testutil)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
add_executable(fleet_tests fleet_test.cc)
target_link_libraries(fleet_tests PRIVATE gyrocomp_client gyrocomp_sim
  gyrocomp_registry client_remote_testutil PkgConfig::LIBPQ gyrocomp_testutil
  GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_options(fleet_tests PRIVATE ${GYROCOMP_WARNINGS})
add_dependencies(fleet_tests gyrocomp-server)
add_test(NAME fleet_postgres_tests COMMAND fleet_tests)
set_tests_properties(fleet_postgres_tests PROPERTIES TIMEOUT 600)
