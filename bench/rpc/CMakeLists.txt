# gyrocomp-compensate-driver: Compensate load against gyrocomp-server or
# gyrocomp-echo (run_floor.sh compares the two). gyrocomp_bench_process:
# CPU time and RSS of a process, shared with bench/fleet.
add_library(gyrocomp_bench_process STATIC cpu_time.cc)
target_include_directories(gyrocomp_bench_process PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp_bench_process PRIVATE ${GYROCOMP_WARNINGS})

add_executable(gyrocomp-compensate-driver stream_load.cc compensate_driver_main.cc)
target_link_libraries(gyrocomp-compensate-driver PRIVATE gyrocomp_bench_process gyrocomp_proto
                      gRPC::grpc++ CLI11::CLI11 absl::status absl::statusor absl::strings)
target_include_directories(gyrocomp-compensate-driver PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp-compensate-driver PRIVATE ${GYROCOMP_WARNINGS})
