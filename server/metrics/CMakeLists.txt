# gyrocomp_server_metrics: Prometheus metric primitives, the text exposition
# format and the HTTP endpoint that serves it (Debian's cpp-httplib). No
# gRPC, no engine.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
gyrocomp_library(gyrocomp_server_metrics
  DEPS absl::status absl::statusor absl::strings
  PRIVATE_DEPS PkgConfig::HTTPLIB Threads::Threads)
