gyrocomp_library(gyrocomp_nn DEPS Eigen3::Eigen absl::status absl::statusor PRIVATE_DEPS absl::strings)
# Network::Forward and the batched BlockEvaluator must round identically:
# never fuse a*b+c into one FMA (it would round differently from the separate
# multiply and add, and differently between the scalar and vector loops).
target_compile_options(gyrocomp_nn PRIVATE -ffp-contract=off)
