# End-to-end tests of the client library and the CLI's remote verbs against a
# real gyrocomp-server subprocess on 127.0.0.1 (tests/client/remote).
if(NOT TARGET gyrocomp_client OR NOT TARGET gyrocomp-server)
  return()
endif()

add_library(client_remote_testutil STATIC cli_runner.cc)
target_link_libraries(client_remote_testutil PUBLIC gyrocomp_testutil gyrocomp_server_process absl::status absl::statusor
                      absl::strings absl::time)
target_compile_options(client_remote_testutil PRIVATE ${GYROCOMP_WARNINGS})
target_compile_definitions(client_remote_testutil PRIVATE
  GYROCOMP_CLI_PATH="$<TARGET_FILE:gyrocomp>")

gyrocomp_test(client_remote_tests DEPS gyrocomp_client gyrocomp_sim client_remote_testutil)
if(TARGET client_remote_tests)  # not in a build of only some suites
  add_dependencies(client_remote_tests gyrocomp-server gyrocomp)
endif()

# The installed package: cmake --install into a temp prefix, build
# client/examples against it, run them (client/examples/README.md).
add_test(NAME client_installed_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_package_test.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:gyrocomp-server> $<TARGET_FILE:gyrocomp>)
set_tests_properties(client_installed_package PROPERTIES TIMEOUT 900)
