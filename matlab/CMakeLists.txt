# gyrocomp_matlab: MATLAB .mat output (libmatio, found with pkg-config) of
# compensated series, scores and models, for `--format mat`
# (docs/MATLAB.md). The reference script gyrocomp_drift.m lives here too.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
gyrocomp_library(gyrocomp_matlab
  DEPS gyrocomp_model gyrocomp_live absl::status nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::MATIO)
