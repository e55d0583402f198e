# SQLiteCpp: some tests inspect or tamper with the registry file directly.
gyrocomp_test(registry_tests DEPS gyrocomp_registry SQLiteCpp absl::strings
              absl::str_format Threads::Threads)
