# The gyrocomp server: a gRPC-free engine, the gRPC service layer and the
# gyrocomp-server executable.
add_subdirectory(metrics)  # gyrocomp_server_metrics
add_subdirectory(engine)  # gyrocomp_engine
add_subdirectory(rpc)     # gyrocomp_rpc
add_subdirectory(http)    # gyrocomp_http: the web console and its JSON API

add_executable(gyrocomp-server gyrocomp_server_main.cc)
target_link_libraries(gyrocomp-server PRIVATE gyrocomp_rpc gyrocomp_http gyrocomp_base spdlog::spdlog
                      absl::status)
target_include_directories(gyrocomp-server PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp-server PRIVATE ${GYROCOMP_WARNINGS})
