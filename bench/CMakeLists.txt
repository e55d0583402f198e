file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gyrocomp_core gyrocomp_sim gyrocomp_fixtures benchmark::benchmark benchmark::benchmark_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${GYROCOMP_WARNINGS})
endforeach()
add_subdirectory(loadgen)  # gyrocomp-loadgen

# Server-level benchmarks (need the generated gRPC code).
if(TARGET gyrocomp_proto)
  add_subdirectory(echo)   # gyrocomp-echo
  add_subdirectory(rpc)    # gyrocomp-compensate-driver
  add_subdirectory(fleet)  # gyrocomp-seed-registry
endif()
add_subdirectory(peers)  # gyrocomp-peer-data, gyrocomp-peer-train
# The Live tap lives in the server's engine.
if(TARGET open_streams_bench AND TARGET gyrocomp_engine)
  target_link_libraries(open_streams_bench PRIVATE gyrocomp_engine)
endif()
# So does the shadow runner.
if(TARGET shadow_session_bench AND TARGET gyrocomp_engine)
  target_link_libraries(shadow_session_bench PRIVATE gyrocomp_engine)
endif()
