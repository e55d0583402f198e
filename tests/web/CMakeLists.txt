# The web console in headless Chromium (Debian's chromium, chromium-driver,
# python3-selenium; scripts/setup installs them) against a real
# gyrocomp-server with a real SQLite registry and tokens file.
add_test(NAME web.console
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/console_test.py
                 --server $<TARGET_FILE:gyrocomp-server> --cli $<TARGET_FILE:gyrocomp>
                 --screenshots ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(web.console PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
