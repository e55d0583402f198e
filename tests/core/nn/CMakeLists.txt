gyrocomp_test(core_nn_tests DEPS gyrocomp_nn)
