# gyrocomp_export: the portable model export file. No gRPC, no SQLite, no
# core: a navigation computer's client can read it with this library alone.
gyrocomp_library(gyrocomp_export
  DEPS absl::status absl::statusor absl::time
  PRIVATE_DEPS absl::strings nlohmann_json::nlohmann_json OpenSSL::Crypto)
