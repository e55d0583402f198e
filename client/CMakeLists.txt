# The CLI's offline verbs need only core and sim; remote verbs join with the client library.
add_executable(gyrocomp cli/gyrocomp_main.cc)
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
list(FILTER cli_srcs EXCLUDE REGEX ".*_main\\.cc$")
target_sources(gyrocomp PRIVATE ${cli_srcs})
target_link_libraries(gyrocomp PRIVATE gyrocomp_core gyrocomp_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(gyrocomp PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp PRIVATE ${GYROCOMP_WARNINGS})
