# gyrocomp_version: the project's one version, for every program and the
# metrics. build_info.cc is generated at configure time from CMake's
# project(VERSION) and `git describe` (or -DGYROCOMP_GIT_DESCRIBE=..., e.g.
# in a container build without .git). configure_file rewrites it only when
# its text changes, and only this one file includes it, so a new commit
# recompiles one file and relinks the programs.
set(GYROCOMP_GIT_DESCRIBE "" CACHE STRING
    "git describe of the sources; empty: ask git at configure time")
set(git_describe "${GYROCOMP_GIT_DESCRIBE}")
if(git_describe STREQUAL "")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --tags --always --dirty
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE git_describe OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE git_rc ERROR_QUIET)
    if(NOT git_rc EQUAL 0)
      set(git_describe "")
    endif()
  endif()
endif()
if(git_describe STREQUAL "")
  set(git_describe "unknown")
endif()
set(GYROCOMP_GIT_REVISION "${git_describe}" PARENT_SCOPE)
configure_file(build_info.cc.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc @ONLY)

add_library(gyrocomp_version STATIC ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc version.cc)
target_include_directories(gyrocomp_version PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_options(gyrocomp_version PRIVATE ${GYROCOMP_WARNINGS})
set_target_properties(gyrocomp_version PROPERTIES POSITION_INDEPENDENT_CODE ON)
