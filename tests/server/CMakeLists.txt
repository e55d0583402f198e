# Server tests: engine units, services over TCP loopback, the real binary.
gyrocomp_test(server_tests DEPS gyrocomp_rpc gyrocomp_engine gyrocomp_export gyrocomp_proto)
