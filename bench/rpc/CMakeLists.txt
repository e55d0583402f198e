# gyrocomp-compensate-driver: Compensate load against gyrocomp-server or
# gyrocomp-echo (run_floor.sh compares the two).
add_executable(gyrocomp-compensate-driver cpu_time.cc stream_load.cc compensate_driver_main.cc)
target_link_libraries(gyrocomp-compensate-driver PRIVATE gyrocomp_proto gRPC::grpc++ CLI11::CLI11
                      absl::status absl::statusor absl::strings)
target_include_directories(gyrocomp-compensate-driver PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp-compensate-driver PRIVATE ${GYROCOMP_WARNINGS})
