# gyrocomp_rpc: gRPC service classes, proto <-> domain conversion, status
# mapping, authorisation, options and the server runner.
gyrocomp_library(gyrocomp_rpc UNITY
  DEPS gyrocomp_engine gyrocomp_server_metrics gyrocomp_proto gRPC::grpc++ gRPC::grpc++_reflection
       absl::status absl::statusor
  PRIVATE_DEPS gyrocomp_version CLI11::CLI11 spdlog::spdlog OpenSSL::Crypto absl::strings absl::time
               nlohmann_json::nlohmann_json)
