# Registry at fleet scale: a seeding tool and the registry RPC benchmark.
add_executable(gyrocomp-seed-registry seed_registry_main.cc)
target_link_libraries(gyrocomp-seed-registry PRIVATE gyrocomp_registry gyrocomp_model CLI11::CLI11
                      absl::strings absl::str_format)
target_include_directories(gyrocomp-seed-registry PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp-seed-registry PRIVATE ${GYROCOMP_WARNINGS})

add_executable(gyrocomp-registry-fleet registry_fleet_main.cc)
target_link_libraries(gyrocomp-registry-fleet PRIVATE gyrocomp_bench_process gyrocomp_proto gRPC::grpc++
                      CLI11::CLI11 absl::str_format)
target_include_directories(gyrocomp-registry-fleet PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp-registry-fleet PRIVATE ${GYROCOMP_WARNINGS})
