# Installs the client SDK as the CMake package `gyrocomp`:
#   find_package(gyrocomp CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE gyrocomp::client)
# Everything goes into the install component `gyrocomp_sdk`
# (cmake --install BUILD --component gyrocomp_sdk --prefix DIR): the client
# library, the static libraries it links (core, which reads export files,
# and the generated protocol code), the public client headers and the core headers they
# include, and the package files.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(gyrocomp_sdk_targets
  gyrocomp_client gyrocomp_proto
  gyrocomp_core gyrocomp_base gyrocomp_data gyrocomp_nn gyrocomp_metrics gyrocomp_model gyrocomp_train gyrocomp_live)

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
set_property(TARGET gyrocomp_proto PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_proto_build_includes}")

set_target_properties(gyrocomp_client PROPERTIES EXPORT_NAME client)
set_target_properties(gyrocomp_core PROPERTIES EXPORT_NAME core)

install(TARGETS ${gyrocomp_sdk_targets}
  EXPORT gyrocompTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT gyrocomp_sdk
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Public client headers (the rest of client/*.h is internal and includes
# generated code).
install(FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/alarm_types.h
  ${CMAKE_CURRENT_SOURCE_DIR}/client.h
  ${CMAKE_CURRENT_SOURCE_DIR}/client_options.h
  ${CMAKE_CURRENT_SOURCE_DIR}/compensate_stream.h
  ${CMAKE_CURRENT_SOURCE_DIR}/evaluate_types.h
  ${CMAKE_CURRENT_SOURCE_DIR}/grpc_status.h
  ${CMAKE_CURRENT_SOURCE_DIR}/local_compensator.h
  ${CMAKE_CURRENT_SOURCE_DIR}/model_selector.h
  ${CMAKE_CURRENT_SOURCE_DIR}/registry_types.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sample_batch.h
  ${CMAKE_CURRENT_SOURCE_DIR}/serving_status.h
  ${CMAKE_CURRENT_SOURCE_DIR}/train_types.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/client COMPONENT gyrocomp_sdk)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/core COMPONENT gyrocomp_sdk
  FILES_MATCHING PATTERN "*.h")

set(gyrocomp_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/gyrocomp)
install(EXPORT gyrocompTargets NAMESPACE gyrocomp:: DESTINATION ${gyrocomp_cmake_dir}
  COMPONENT gyrocomp_sdk)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/gyrocompConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gyrocompConfig.cmake INSTALL_DESTINATION ${gyrocomp_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gyrocompConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gyrocompConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/gyrocompConfigVersion.cmake
  DESTINATION ${gyrocomp_cmake_dir} COMPONENT gyrocomp_sdk)
