# The gyrocomp Python package (python/, docs/PYTHON.md): installed into a
# temporary venv over Debian's python3-grpcio, then its unittest tests run
# against the real gyrocomp-server and gyrocomp CLI (scripts/setup's test
# layer installs what they need).
add_test(NAME python_package_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_tests.py
                 --source ${PROJECT_SOURCE_DIR} --server $<TARGET_FILE:gyrocomp-server>
                 --cli $<TARGET_FILE:gyrocomp>)
set_tests_properties(python_package_test PROPERTIES TIMEOUT 600)
