# gyrocomp_model: Model, compensator, model codec and the portable export
# file (which a navigation computer reads with the client library alone).
gyrocomp_library(gyrocomp_model
  DEPS gyrocomp_base gyrocomp_data gyrocomp_nn gyrocomp_metrics absl::status absl::statusor absl::time
  PRIVATE_DEPS OpenSSL::Crypto absl::strings nlohmann_json::nlohmann_json)
