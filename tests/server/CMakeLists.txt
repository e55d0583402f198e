# Server tests: engine units, services over TCP loopback, the real binary,
# and a Python station script.
add_library(gyrocomp_server_testutil STATIC test_server.cc)
target_link_libraries(gyrocomp_server_testutil PUBLIC gyrocomp_rpc gyrocomp_sim gyrocomp_testutil
                      GTest::gtest spdlog::spdlog)
target_include_directories(gyrocomp_server_testutil PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp_server_testutil PRIVATE ${GYROCOMP_WARNINGS})

gyrocomp_test(server_tests DEPS gyrocomp_server_testutil gyrocomp_rpc gyrocomp_engine
              gyrocomp_export gyrocomp_sim gyrocomp_proto)
# The restart test runs the real binary.
if(TARGET server_tests)
  add_dependencies(server_tests gyrocomp-server)
endif()
