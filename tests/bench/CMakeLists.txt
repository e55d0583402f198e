# Smoke runs of the benchmark scripts (bench/rpc, bench/fleet, bench/peers).
foreach(what floor fleet peers)
  add_test(NAME bench_smoke_${what}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke_test.sh ${what} ${PROJECT_BINARY_DIR})
  # 77: the peers' optional packages are missing (the script says which).
  set_tests_properties(bench_smoke_${what} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
