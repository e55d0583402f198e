gyrocomp_library(gyrocomp_nn DEPS Eigen3::Eigen absl::status absl::statusor)
