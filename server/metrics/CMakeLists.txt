# gyrocomp_server_metrics: metric primitives the engine counts with
# (Histogram, StatusCodeCounts), scrape-time metric families and the
# process_* metrics in prometheus-cpp's types (Debian's prometheus-cpp-dev;
# its TextSerializer writes the exposition), and the HTTP endpoint that
# serves it (Debian's cpp-httplib). No gRPC, no engine.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_package(prometheus-cpp CONFIG REQUIRED)
gyrocomp_library(gyrocomp_server_metrics
  DEPS absl::status absl::statusor absl::strings prometheus-cpp::core
  PRIVATE_DEPS PkgConfig::HTTPLIB Threads::Threads)
