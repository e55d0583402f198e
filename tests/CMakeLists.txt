add_library(gyrocomp_testutil INTERFACE)
target_include_directories(gyrocomp_testutil INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(gyrocomp_testutil INTERFACE gyrocomp_fixtures absl::status absl::statusor GTest::gmock)

# The real server binary as a child process (tests/testutil/server_process.h).
if(TARGET gyrocomp-server)
  add_library(gyrocomp_server_process STATIC testutil/server_process.cc)
  target_link_libraries(gyrocomp_server_process PUBLIC gyrocomp_testutil gyrocomp_base gRPC::grpc++
                        absl::status absl::statusor absl::strings absl::time)
  target_compile_options(gyrocomp_server_process PRIVATE ${GYROCOMP_WARNINGS})
  target_compile_definitions(gyrocomp_server_process PRIVATE
    GYROCOMP_SERVER_PATH="$<TARGET_FILE:gyrocomp-server>")
endif()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(reproduction)
add_subdirectory(registry)
if(TARGET gyrocomp_rpc)
  add_subdirectory(server)
  add_subdirectory(reliability)
endif()
add_subdirectory(client)
add_subdirectory(matlab)  # --format mat: matio, scipy.io.loadmat, Octave
if(TARGET gyrocomp-server AND TARGET gyrocomp)
  add_subdirectory(python)  # the Python package against the real server
endif()
add_subdirectory(fleet)
add_subdirectory(prometheus)  # the alerting rules, through promtool
if(TARGET gyrocomp_http)
  add_subdirectory(web)  # the console in headless Chromium
endif()
if(GYROCOMP_FUZZ)
  add_subdirectory(fuzz)
endif()
if(GYROCOMP_BUILD_BENCH AND TARGET gyrocomp_rpc)
  add_subdirectory(bench)  # smoke runs of the benchmark scripts
endif()
