# Scale-out: gyrocomp-server replicas on one PostgreSQL registry, their drift alarms included
# (tests/fleet). One ctest entry: the binary starts its own cluster.
if(NOT TARGET client_remote_testutil)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(fleet_tests ${srcs})
# cpp-httplib's client scrapes the replicas' metrics endpoints.
target_link_libraries(fleet_tests PRIVATE gyrocomp_client gyrocomp_sim
  gyrocomp_registry client_remote_testutil PkgConfig::LIBPQ PkgConfig::HTTPLIB
  gyrocomp_testutil GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_options(fleet_tests PRIVATE ${GYROCOMP_WARNINGS})
add_dependencies(fleet_tests gyrocomp-server gyrocomp)
add_test(NAME fleet_postgres_tests COMMAND fleet_tests)
set_tests_properties(fleet_postgres_tests PROPERTIES TIMEOUT 600)
