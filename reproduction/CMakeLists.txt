# gyrocomp_reproduction: the paper's experiments on simulated benches
# (docs/REPRODUCTION.md), used by `gyrocomp reproduce` and its tests.
gyrocomp_library(gyrocomp_reproduction DEPS gyrocomp_core gyrocomp_sim absl::status absl::statusor)
