# gyrocomp-echo: the bare gRPC floor that Compensate is measured against.
add_executable(gyrocomp-echo echo_service.cc echo_main.cc)
target_link_libraries(gyrocomp-echo PRIVATE gyrocomp_base gyrocomp_proto gRPC::grpc++ CLI11::CLI11)
target_include_directories(gyrocomp-echo PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp-echo PRIVATE ${GYROCOMP_WARNINGS})
