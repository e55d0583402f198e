# gyrocomp_client: the C++ client library (remote calls), from client/*.cc,
# once the protocol exists; offline compensation is gyrocomp_local (local/).
if(TARGET gyrocomp_proto)
  file(GLOB client_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  if(client_srcs)
    gyrocomp_library(gyrocomp_client
      DEPS gyrocomp_local gyrocomp_core gyrocomp_proto gyrocomp_proto_samples gRPC::grpc++ absl::status absl::statusor
           absl::time
      PRIVATE_DEPS absl::strings)
    add_library(gyrocomp::client ALIAS gyrocomp_client)
  endif()
endif()

# The `gyrocomp` CLI: offline verbs need only core and sim; remote verbs use
# the client library.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
# One translation unit: each of the CLI's files pays the same CLI11,
# nlohmann-json, gRPC and Eigen headers, so compiling them together takes
# about a ninth of the CPU (docs/RELIABILITY.md "Time in CI").
gyrocomp_unity_sources(cli_units gyrocomp 1 ${cli_srcs})
add_executable(gyrocomp ${cli_units})
target_link_libraries(gyrocomp PRIVATE gyrocomp_core gyrocomp_plot gyrocomp_sim gyrocomp_reproduction gyrocomp_version gyrocomp_matlab CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET gyrocomp_client)
  target_link_libraries(gyrocomp PRIVATE gyrocomp_client)
endif()
target_include_directories(gyrocomp PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp PRIVATE ${GYROCOMP_WARNINGS})
