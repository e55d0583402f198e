# gyrocomp-loadgen: concurrent Compensate streams or a training storm
# against a gyrocomp server on this machine (bench/README.md).
file(GLOB loadgen_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(gyrocomp-loadgen ${loadgen_srcs})
target_link_libraries(gyrocomp-loadgen PRIVATE gyrocomp_base gyrocomp_proto gyrocomp_proto_samples gyrocomp_sim gRPC::grpc++
                      CLI11::CLI11 absl::strings absl::status absl::statusor Threads::Threads)
target_include_directories(gyrocomp-loadgen PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_compile_options(gyrocomp-loadgen PRIVATE ${GYROCOMP_WARNINGS})
