# The Python package (python/, docs/PYTHON.md) as the install component
# gyrocomp_python, which the package python3-gyrocomp holds
# (cmake/GyrocompPackage.cmake): `cmake --install BUILD --component
# gyrocomp_python [--prefix DIR]` builds it with python/setup.py, its gRPC
# stubs generated from this tree's proto/, and puts the modules and their
# metadata in lib/python3/dist-packages, Debian's folder for packaged
# modules. A plain `cmake --install` leaves it out: it needs python3 with
# python3-setuptools and the protocol compiler's Python plugin
# (protobuf-compiler-grpc), which only scripts/setup's test layer installs.
set(gyrocomp_python_dir lib/python3/dist-packages)
install(CODE "
  set(_build \"${PROJECT_BINARY_DIR}/python-package\")
  file(REMOVE_RECURSE \"\${_build}\")
  execute_process(
    COMMAND python3 setup.py --quiet build --build-base \"\${_build}\"
            --build-lib \"\${_build}/lib\" egg_info --egg-base \"\${_build}\"
    WORKING_DIRECTORY \"${PROJECT_SOURCE_DIR}/python\"
    RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR \"gyrocomp_python: python/setup.py build failed (\${_rc}); \"
      \"it needs python3-setuptools and protobuf-compiler-grpc\")
  endif()
  file(GLOB _egg_info \"\${_build}/*.egg-info\")
  file(INSTALL \"\${_build}/lib/gyrocomp\" \${_egg_info}
    DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${gyrocomp_python_dir}\"
    PATTERN __pycache__ EXCLUDE)
" COMPONENT gyrocomp_python EXCLUDE_FROM_ALL)
