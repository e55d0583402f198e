# Server tests: engine units, services over TCP loopback, the real binary,
# and a Python station script.
add_library(gyrocomp_server_testutil STATIC test_server.cc test_certificates.cc)
target_link_libraries(gyrocomp_server_testutil PUBLIC gyrocomp_rpc gyrocomp_proto_samples gyrocomp_sim gyrocomp_testutil
                      gyrocomp_server_process
                      GTest::gtest spdlog::spdlog)
target_include_directories(gyrocomp_server_testutil PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(gyrocomp_server_testutil PRIVATE ${GYROCOMP_WARNINGS})

gyrocomp_test(server_tests DEPS gyrocomp_server_testutil gyrocomp_rpc gyrocomp_engine
              gyrocomp_sim gyrocomp_proto gyrocomp_version nlohmann_json::nlohmann_json)
# The restart test runs the real binary.
if(TARGET server_tests)
  add_dependencies(server_tests gyrocomp-server)
endif()

# The Python station (tests/server/station.py) with Debian's python3-grpcio;
# its stubs are generated at build time into the build tree.
set(GYROCOMP_PYTHON /usr/bin/python3)
execute_process(COMMAND ${GYROCOMP_PYTHON} -c "import grpc, grpc_tools.protoc"
                RESULT_VARIABLE py_grpc_missing OUTPUT_QUIET ERROR_QUIET)
if(py_grpc_missing)
  message(STATUS "python3-grpcio / python3-grpc-tools missing: station.py test skipped")
else()
  set(py_out ${CMAKE_CURRENT_BINARY_DIR}/py)
  set(py_stubs)
  foreach(name samples compensation registry)
    list(APPEND py_stubs ${py_out}/gyrocomp/v1/${name}_pb2.py ${py_out}/gyrocomp/v1/${name}_pb2_grpc.py)
  endforeach()
  add_custom_command(
    OUTPUT ${py_stubs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${py_out}
    COMMAND ${GYROCOMP_PYTHON} -m grpc_tools.protoc -I${GYROCOMP_PROTO_ROOT}
            --python_out=${py_out} --grpc_python_out=${py_out} ${GYROCOMP_PROTO_FILES}
    DEPENDS ${GYROCOMP_PROTO_FILES}
    COMMENT "Python stubs for tests/server/station.py"
    VERBATIM)
  add_custom_target(gyrocomp_python_stubs ALL DEPENDS ${py_stubs})
  add_test(NAME server.station_py
           COMMAND ${GYROCOMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/station.py
                   --server $<TARGET_FILE:gyrocomp-server> --stubs ${py_out})
  set_tests_properties(server.station_py PROPERTIES TIMEOUT 300)
endif()
# The metrics test scrapes the endpoint with cpp-httplib's client.
if(TARGET server_tests)
  target_link_libraries(server_tests PRIVATE gyrocomp_server_metrics PkgConfig::HTTPLIB)
endif()
add_subdirectory(http)  # the console listener (gyrocomp_http)
