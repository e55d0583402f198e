# The --format mat files (docs/MATLAB.md): their fields through
# scipy.io.loadmat (python3-scipy, `test` layer) always; the reference
# script matlab/gyrocomp_drift.m in GNU Octave (`octave` layer), skipped
# (77) without it. Both against a real gyrocomp-server.
gyrocomp_test(matlab_tests DEPS gyrocomp_matlab gyrocomp_sim PkgConfig::MATIO)
if(NOT TARGET gyrocomp-server)
  return()
endif()
set(mat_test_args ${CMAKE_CURRENT_SOURCE_DIR}/mat_files_test.py --cli $<TARGET_FILE:gyrocomp>
    --server $<TARGET_FILE:gyrocomp-server> --source-dir ${PROJECT_SOURCE_DIR})
add_test(NAME matlab.mat_files COMMAND /usr/bin/python3 ${mat_test_args})
add_test(NAME matlab.octave_reference COMMAND /usr/bin/python3 ${mat_test_args} --octave)
set_tests_properties(matlab.mat_files matlab.octave_reference PROPERTIES TIMEOUT 300)
set_tests_properties(matlab.octave_reference PROPERTIES SKIP_RETURN_CODE 77)
