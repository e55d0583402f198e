# gyrocomp_engine: sessions, training jobs, worker pool, model cache.
# No gRPC types here; server/rpc converts messages and calls this.
gyrocomp_library(gyrocomp_engine UNITY
  DEPS gyrocomp_core gyrocomp_registry gyrocomp_server_metrics Threads::Threads
       absl::status absl::statusor absl::strings absl::time
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
