# gyrocomp_base: what every part of the tree shares and that is not
# numerics: status macros, whole-file I/O, SHA-256, the serial rule, the
# bearer tokens file and secret-file modes. No gRPC, no SQLite.
gyrocomp_library(gyrocomp_base
  DEPS absl::status absl::statusor
  PRIVATE_DEPS absl::strings absl::str_format OpenSSL::Crypto)
