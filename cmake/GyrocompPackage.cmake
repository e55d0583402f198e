# The .debs (cpack -G DEB in a build tree), installed under /usr:
#   gyrocomp          the programs, both libraries with their headers and
#                     CMake/pkg-config files, the docs, and the
#                     gyrocomp-server systemd unit with its own system user
#                     (postinst), state in /var/lib/gyrocomp and settings in
#                     /etc/gyrocomp/gyrocomp-server.conf (a conffile);
#                     Depends from dpkg-shlibdeps plus adduser.
#   python3-gyrocomp  the Python client (cmake/GyrocompPython.cmake), for
#                     every architecture, over Debian's python3-grpcio,
#                     python3-protobuf and python3-numpy.
# The service's files only go into the package (a plain cmake --install
# leaves /etc alone).
install(FILES ${PROJECT_SOURCE_DIR}/packaging/gyrocomp-server.service
  DESTINATION lib/systemd/system COMPONENT gyrocomp_service EXCLUDE_FROM_ALL)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/gyrocomp-server.conf
  DESTINATION /etc/gyrocomp COMPONENT gyrocomp_service EXCLUDE_FROM_ALL)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gyrocomp)
set(CPACK_PACKAGE_VENDOR gyrocomp)
set(CPACK_PACKAGE_CONTACT "gyrocomp maintainers <gyrocomp@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "laser-gyro bias drift compensation from light intensity, with a model registry")
set(CPACK_PACKAGE_DESCRIPTION
  "gyrocomp-server trains, serves and stores per-gyro models that predict the bias drift of \
four-frequency laser gyros from their light intensity (gRPC Train, Compensate and Evaluate \
streams; SQLite or PostgreSQL registry; TLS and tokens; web console). The package also holds the \
gyrocomp command line (offline fit, apply, score, reproduce; remote verbs), the gyrocomp::local \
(no gRPC) and gyrocomp::client C++ libraries, and the documentation.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS adduser)
set(CPACK_DEBIAN_MAIN_PACKAGE_CONTROL_EXTRA
  ${PROJECT_SOURCE_DIR}/packaging/debian/postinst
  ${PROJECT_SOURCE_DIR}/packaging/debian/prerm
  ${PROJECT_SOURCE_DIR}/packaging/debian/postrm
  ${PROJECT_SOURCE_DIR}/packaging/debian/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# One package a group: main (every C++ component) and python.
set(CPACK_COMPONENTS_ALL gyrocomp_local gyrocomp_client gyrocomp_programs gyrocomp_docs
    gyrocomp_service gyrocomp_python)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ONE_PER_GROUP)
set(CPACK_DEBIAN_MAIN_PACKAGE_NAME gyrocomp)
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-gyrocomp)
set(CPACK_DEBIAN_PYTHON_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_PACKAGE_CONTROL_EXTRA
  ${PROJECT_SOURCE_DIR}/packaging/debian/python3-gyrocomp/postinst
  ${PROJECT_SOURCE_DIR}/packaging/debian/python3-gyrocomp/prerm)
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "python3 (>= 3.9), python3-grpcio, python3-protobuf, python3-numpy")
set(CPACK_DEBIAN_PYTHON_PACKAGE_SUGGESTS "python3-pandas, gyrocomp")
set(CPACK_DEBIAN_MAIN_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "The Python client of gyrocomp-server (package gyrocomp): \
train, compensate and evaluate laser-gyro bias drift models and use the model registry from Python \
test stations, with numpy batches, pandas DataFrames or CSV records, and errors as exceptions \
carrying the gRPC status code.")
include(CPack)
foreach(component gyrocomp_local gyrocomp_client gyrocomp_programs gyrocomp_docs gyrocomp_service)
  cpack_add_component(${component} GROUP main)
endforeach()
cpack_add_component(gyrocomp_python GROUP python)
cpack_add_component_group(main)
cpack_add_component_group(python)
