# gyrocomp_plot: SVG figures for reports (the CLI's `gyrocomp plot` and the
# server's console draw with this one module).
gyrocomp_library(gyrocomp_plot DEPS gyrocomp_metrics absl::status absl::statusor absl::strings)
