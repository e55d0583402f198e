# gyrocomp_http: the web console (pages from web/, compiled in) and its
# JSON API over cpp-httplib, a thin edge over the engine with the gRPC
# services' tokens and roles. Started by gyrocomp-server's main.
gyrocomp_library(gyrocomp_http
  DEPS gyrocomp_rpc gyrocomp_engine absl::status absl::statusor
  PRIVATE_DEPS gyrocomp_web_assets gyrocomp_plot PkgConfig::HTTPLIB OpenSSL::SSL OpenSSL::Crypto
               nlohmann_json::nlohmann_json absl::strings absl::time spdlog::spdlog Threads::Threads)
