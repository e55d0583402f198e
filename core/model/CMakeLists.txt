gyrocomp_library(gyrocomp_model DEPS gyrocomp_data gyrocomp_nn gyrocomp_metrics absl::status absl::statusor PRIVATE_DEPS OpenSSL::Crypto)
