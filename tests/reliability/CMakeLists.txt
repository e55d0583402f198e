# Reliability: faults against the real server binary (kill -9, a full disk,
# clients that vanish or stall) and the soak under gyrocomp-loadgen.
gyrocomp_test(reliability_tests DEPS gyrocomp_server_testutil gyrocomp_rpc gyrocomp_registry
              gyrocomp_sim gyrocomp_proto)
if(TARGET reliability_tests)
  add_dependencies(reliability_tests gyrocomp-server)
  # secured_load_test.cc runs the load generator (skipped without it).
  if(GYROCOMP_BUILD_BENCH)
    add_dependencies(reliability_tests gyrocomp-loadgen)
  endif()
endif()

# 64 Compensate streams for 30 s: no errors, RSS growth under 10 %, open
# streams back to 0 (tests/reliability/soak.py).
if(GYROCOMP_BUILD_BENCH)
  add_test(NAME reliability.soak
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/soak.py
                   --server $<TARGET_FILE:gyrocomp-server>
                   --loadgen $<TARGET_FILE:gyrocomp-loadgen>)
  set_tests_properties(reliability.soak PROPERTIES TIMEOUT 300)
endif()
