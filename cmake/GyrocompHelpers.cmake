# Helpers that keep each folder's CMakeLists.txt a few lines.

# Project code is warning-clean.
set(GYROCOMP_WARNINGS -Wall -Wextra -Wpedantic)
if(GYROCOMP_WERROR)
  list(APPEND GYROCOMP_WARNINGS -Werror)
endif()

# gyrocomp_unity_sources(VAR NAME BATCHES SOURCES...): writes BATCHES unity
# translation units for target NAME into the build tree, each #including its
# share of SOURCES by the path under the source root, and sets VAR to them.
# The units' text is the same in every checkout, so ccache (with its
# base_dir, scripts/build) reuses them from a clone at another path, which
# CMake's UNITY_BUILD (absolute paths) cannot. The files' file-local names
# (anonymous namespaces, statics) must differ within a unit.
function(gyrocomp_unity_sources var name batches)
  set(srcs ${ARGN})
  list(SORT srcs)
  list(LENGTH srcs n)
  math(EXPR per "(${n} + ${batches} - 1) / ${batches}")
  set(units "")
  set(i 0)
  foreach(src IN LISTS srcs)
    math(EXPR k "${i} / ${per}")
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${src})
    string(APPEND text_${k} "#include \"${rel}\"\n")
    list(APPEND units ${CMAKE_CURRENT_BINARY_DIR}/${name}_unity_${k}.cc)
    math(EXPR i "${i} + 1")
  endforeach()
  list(REMOVE_DUPLICATES units)
  set(k 0)
  foreach(unit IN LISTS units)
    file(CONFIGURE OUTPUT ${unit} CONTENT "${text_${k}}" @ONLY)
    math(EXPR k "${k} + 1")
  endforeach()
  set(${var} ${units} PARENT_SCOPE)
endfunction()

# gyrocomp_library(NAME [UNITY] [DEPS public...] [PRIVATE_DEPS private...])
# One static library from every *.cc in the calling folder. Includes are
# repo-rooted ("core/nn/network.h"). UNITY compiles the files as two unity
# translation units (gyrocomp_unity_sources above).
function(gyrocomp_library name)
  cmake_parse_arguments(A "UNITY" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  list(FILTER srcs EXCLUDE REGEX ".*_main\\.cc$")
  if(NOT srcs)
    # A folder whose sources have not landed yet: header-only for now.
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    target_link_libraries(${name} INTERFACE ${A_DEPS})
    return()
  endif()
  if(A_UNITY)
    # Two translation units, one a core: every file of such a library pays
    # the same gRPC, protobuf and abseil headers (docs/RELIABILITY.md "Time
    # in CI").
    gyrocomp_unity_sources(srcs ${name} 2 ${srcs})
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}>)
  target_link_libraries(${name} PUBLIC ${A_DEPS} PRIVATE ${A_PRIVATE_DEPS})
  target_compile_options(${name} PRIVATE ${GYROCOMP_WARNINGS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# A build that runs only some test suites (the TSan tree, scripts/sanitize)
# compiles only the test files that define or instantiate them:
# -DGYROCOMP_TEST_SUITES="SuiteA|Prefix/SuiteB|..." (ctest name prefixes).
set(GYROCOMP_TEST_SUITES "" CACHE STRING
    "Only test files of these suites (A|B|Prefix/C); empty: every test file")

# gyrocomp_test_sources(VAR): drops from the list VAR the test files that
# neither define (TEST, TEST_F, TEST_P) nor instantiate a suite of
# GYROCOMP_TEST_SUITES; with it empty, VAR stays as it is.
function(gyrocomp_test_sources var)
  if(GYROCOMP_TEST_SUITES STREQUAL "")
    return()
  endif()
  string(REGEX REPLACE "[A-Za-z0-9_]+/" "" suites "${GYROCOMP_TEST_SUITES}")
  set(kept)
  foreach(src ${${var}})
    file(STRINGS ${src} hits REGEX
         "(TEST(_F|_P)? *\\( *(${suites}) *,)|(_SUITE(_P)? *\\((.*, *)?(${suites}) *[,)])")
    if(hits)
      list(APPEND kept ${src})
    endif()
  endforeach()
  set(${var} ${kept} PARENT_SCOPE)
endfunction()

# gyrocomp_test(NAME [DEPS libs...])
# One GoogleTest executable from every *_test.cc in the calling folder; each
# test case is registered with CTest.
function(gyrocomp_test name)
  cmake_parse_arguments(A "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  gyrocomp_test_sources(srcs)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${A_DEPS} gyrocomp_testutil
                        GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${GYROCOMP_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT
                       "GYROCOMP_BUILD_DIR=${PROJECT_BINARY_DIR};GYROCOMP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
