gyrocomp_test(sim_tests DEPS gyrocomp_sim Eigen3::Eigen)
