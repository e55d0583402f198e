gyrocomp_test(client_tests DEPS gyrocomp_core gyrocomp_sim nlohmann_json::nlohmann_json)
if(TARGET client_tests)
  add_dependencies(client_tests gyrocomp)
endif()

# End-to-end tests of the client library and the remote CLI verbs.
add_subdirectory(remote)
