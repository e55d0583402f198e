add_library(gyrocomp_testutil INTERFACE)
target_include_directories(gyrocomp_testutil INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(gyrocomp_testutil INTERFACE gyrocomp_fixtures absl::status absl::statusor GTest::gmock)

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(reproduction)
add_subdirectory(registry)
if(TARGET gyrocomp_rpc)
  add_subdirectory(server)
  add_subdirectory(reliability)
endif()
add_subdirectory(client)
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
