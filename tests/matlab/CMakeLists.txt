# matlab/: the .mat writer read back through matio, the JSON and model
# conversions.
gyrocomp_test(matlab_tests DEPS gyrocomp_matlab gyrocomp_sim PkgConfig::MATIO)
