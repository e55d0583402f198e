gyrocomp_test(sim_tests DEPS gyrocomp_sim gyrocomp_core)
