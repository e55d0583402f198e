# gyrocomp_local: offline compensation for navigation software, with no gRPC
# or protobuf: the model file, LocalCompensator and the batch types, over the
# core numerics that serving needs (not training: gyrocomp_train).
gyrocomp_library(gyrocomp_local
  DEPS gyrocomp_base gyrocomp_data gyrocomp_nn gyrocomp_metrics gyrocomp_model gyrocomp_live
       absl::status absl::statusor absl::time
  PRIVATE_DEPS absl::strings)
add_library(gyrocomp::local ALIAS gyrocomp_local)
