gyrocomp_test(client_tests DEPS gyrocomp_core gyrocomp_sim)

# End-to-end tests of the client library and the remote CLI verbs.
add_subdirectory(remote)
