# What `cmake --install BUILD [--prefix DIR] [--component C]` puts where
# (FHS, GNUInstallDirs). Components:
#   gyrocomp_local    gyrocomp::local: the model file and LocalCompensator
#                     over the serving core (static libraries, headers), with
#                     no gRPC or protobuf; CMake package `gyrocomp`
#                     (component `local`) and pkg-config `gyrocomp-local`.
#   gyrocomp_client   gyrocomp::client: the remote client over gRPC, with the
#                     training core and the generated protocol code; needs
#                     gyrocomp_local (CMake component `client`, pkg-config
#                     `gyrocomp-client`).
#   gyrocomp_programs gyrocomp, gyrocomp-server, gyrocomp-registry-migrate.
#   gyrocomp_docs     README and docs/ under share/doc/gyrocomp.
# Headers go under include/gyrocomp/ (core/, local/, client/); the targets
# and .pc files put include/gyrocomp and include on the include path, so
# both "local/local_compensator.h" and <gyrocomp/local/local_compensator.h>
# resolve.
# Libraries, CMake and pkg-config files go into Debian's multiarch folder
# (lib/x86_64-linux-gnu) under every prefix, not only /usr, where
# GNUInstallDirs alone would choose it: the .deb installs under /usr from a
# tree configured for /usr/local, and the linker, pkg-config and
# find_package search lib/<multiarch> under /usr and /usr/local alike.
# -DCMAKE_INSTALL_LIBDIR=... still decides.
if(CMAKE_LIBRARY_ARCHITECTURE AND NOT DEFINED CACHE{CMAKE_INSTALL_LIBDIR})
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE} CACHE PATH
      "Object code libraries (lib/<multiarch>)")
endif()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(gyrocomp_include_root ${CMAKE_INSTALL_INCLUDEDIR}/gyrocomp)
set(gyrocomp_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/gyrocomp)
set(gyrocomp_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- gyrocomp_local ---------------------------------------------------------
set(gyrocomp_local_libs gyrocomp_local gyrocomp_live gyrocomp_model gyrocomp_metrics gyrocomp_nn
    gyrocomp_data gyrocomp_base)
set(gyrocomp_local_core_dirs base data nn metrics model live)
set_target_properties(gyrocomp_local PROPERTIES EXPORT_NAME local)
install(TARGETS ${gyrocomp_local_libs}
  EXPORT gyrocompLocalTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT gyrocomp_local
  INCLUDES DESTINATION ${gyrocomp_include_root} ${CMAKE_INSTALL_INCLUDEDIR})
foreach(dir IN LISTS gyrocomp_local_core_dirs)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/${dir}/
    DESTINATION ${gyrocomp_include_root}/core/${dir} COMPONENT gyrocomp_local
    FILES_MATCHING PATTERN "*.h")
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/local/
  DESTINATION ${gyrocomp_include_root}/local COMPONENT gyrocomp_local
  FILES_MATCHING PATTERN "*.h")
install(EXPORT gyrocompLocalTargets NAMESPACE gyrocomp:: DESTINATION ${gyrocomp_cmake_dir}
  COMPONENT gyrocomp_local)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/gyrocompConfig.cmake.in
  ${PROJECT_BINARY_DIR}/gyrocompConfig.cmake INSTALL_DESTINATION ${gyrocomp_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gyrocompConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gyrocompConfig.cmake
              ${PROJECT_BINARY_DIR}/gyrocompConfigVersion.cmake
  DESTINATION ${gyrocomp_cmake_dir} COMPONENT gyrocomp_local)

# pkg-config files find their prefix relative to themselves, so an install
# with another --prefix than the configured one still works.
file(RELATIVE_PATH gyrocomp_pc_to_prefix "/p/${gyrocomp_pc_dir}" "/p")
string(REGEX REPLACE "/$" "" gyrocomp_pc_to_prefix "${gyrocomp_pc_to_prefix}")
function(gyrocomp_pkg_config name)
  configure_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/pkgconfig/${name}.pc.in
    ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc DESTINATION ${gyrocomp_pc_dir}
    ${ARGN})
endfunction()
gyrocomp_pkg_config(gyrocomp-local COMPONENT gyrocomp_local)

# --- gyrocomp_client --------------------------------------------------------
if(TARGET gyrocomp_client)
  # gyrocomp_proto publishes its generated-code directory as a plain build
  # path; an installed target may not carry one, so keep it build-only (the
  # client's public headers include no generated header).
  get_target_property(_proto_includes gyrocomp_proto INTERFACE_INCLUDE_DIRECTORIES)
  set(_proto_build_includes)
  foreach(_dir IN LISTS _proto_includes)
    if(_dir MATCHES "^\\$<")
      list(APPEND _proto_build_includes "${_dir}")
    else()
      list(APPEND _proto_build_includes "$<BUILD_INTERFACE:${_dir}>")
    endif()
  endforeach()
  set_property(TARGET gyrocomp_proto PROPERTY INTERFACE_INCLUDE_DIRECTORIES
    "${_proto_build_includes}")

  set_target_properties(gyrocomp_client PROPERTIES EXPORT_NAME client)
  set_target_properties(gyrocomp_core PROPERTIES EXPORT_NAME core)
  install(TARGETS gyrocomp_client gyrocomp_proto gyrocomp_proto_samples gyrocomp_core gyrocomp_train
    EXPORT gyrocompClientTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT gyrocomp_client
    INCLUDES DESTINATION ${gyrocomp_include_root} ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/train/
    DESTINATION ${gyrocomp_include_root}/core/train COMPONENT gyrocomp_client
    FILES_MATCHING PATTERN "*.h")
  # The public client headers (the rest of client/*.h is internal and
  # includes generated code).
  set(_client_public alarm_types.h client.h client_options.h compensate_stream.h
      evaluate_types.h grpc_status.h model_selector.h registry_types.h serving_status.h
      train_types.h)
  list(TRANSFORM _client_public PREPEND ${PROJECT_SOURCE_DIR}/client/)
  install(FILES ${_client_public} DESTINATION ${gyrocomp_include_root}/client
    COMPONENT gyrocomp_client)
  install(EXPORT gyrocompClientTargets NAMESPACE gyrocomp:: DESTINATION ${gyrocomp_cmake_dir}
    COMPONENT gyrocomp_client)
  gyrocomp_pkg_config(gyrocomp-client COMPONENT gyrocomp_client)
endif()

# --- gyrocomp_programs and gyrocomp_docs ------------------------------------
foreach(program gyrocomp gyrocomp-server gyrocomp-registry-migrate)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
      COMPONENT gyrocomp_programs)
  endif()
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
  COMPONENT gyrocomp_docs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
  COMPONENT gyrocomp_docs)
# The MATLAB/Octave reference script (docs/MATLAB.md), beside the docs.
install(FILES ${PROJECT_SOURCE_DIR}/matlab/gyrocomp_drift.m
  DESTINATION ${CMAKE_INSTALL_DATADIR}/gyrocomp/matlab COMPONENT gyrocomp_docs)
