# Helpers that keep each folder's CMakeLists.txt a few lines.

# Project code is warning-clean.
set(GYROCOMP_WARNINGS -Wall -Wextra -Wpedantic)
if(GYROCOMP_WERROR)
  list(APPEND GYROCOMP_WARNINGS -Werror)
endif()

# gyrocomp_library(NAME [DEPS public...] [PRIVATE_DEPS private...])
# One static library from every *.cc in the calling folder. Includes are
# repo-rooted ("core/nn/network.h").
function(gyrocomp_library name)
  cmake_parse_arguments(A "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  list(FILTER srcs EXCLUDE REGEX ".*_main\\.cc$")
  if(NOT srcs)
    # A folder whose sources have not landed yet: header-only for now.
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    target_link_libraries(${name} INTERFACE ${A_DEPS})
    return()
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
