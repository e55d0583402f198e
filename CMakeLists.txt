cmake_minimum_required(VERSION 3.25)
project(gyrocomp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GYROCOMP_BUILD_TESTS "Build the test suite" ON)
option(GYROCOMP_BUILD_BENCH "Build the benchmarks" ON)
option(GYROCOMP_FUZZ "Build the libFuzzer targets (clang; scripts/sanitize)" OFF)
option(GYROCOMP_WERROR "Warnings are errors in project code" ON)
# scripts/run: only the programs (gyrocomp-server, gyrocomp, gyrocomp-registry-migrate),
# whatever the three options above say; no tests, benchmarks or fuzz targets.
option(GYROCOMP_PROGRAMS_ONLY "Build only the programs: no tests, benchmarks or fuzzers" OFF)
if(GYROCOMP_PROGRAMS_ONLY)
  set(GYROCOMP_BUILD_TESTS OFF)
  set(GYROCOMP_BUILD_BENCH OFF)
  set(GYROCOMP_FUZZ OFF)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GyrocompHelpers)
# ccache, the linker and precompiled headers (cmake/GyrocompBuildSpeed.cmake).
include(GyrocompBuildSpeed)
gyrocomp_use_ccache()
gyrocomp_use_fast_linker()

find_package(Threads REQUIRED)
find_package(absl CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED NO_MODULE)
find_package(SQLiteCpp CONFIG REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)

add_subdirectory(version)
add_subdirectory(core)
add_subdirectory(local)  # gyrocomp_local: LocalCompensator and the model file, no gRPC
add_subdirectory(sim)
add_subdirectory(reproduction)
add_subdirectory(matlab)  # gyrocomp_matlab: .mat output (libmatio)
add_subdirectory(registry)
if(EXISTS ${PROJECT_SOURCE_DIR}/proto/CMakeLists.txt)
  add_subdirectory(proto)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/server/CMakeLists.txt)
  add_subdirectory(web)  # gyrocomp_web_assets: the console, compiled in
  add_subdirectory(server)
endif()
add_subdirectory(client)
include(cmake/GyrocompInstall.cmake)  # cmake --install: components, FHS places
include(cmake/GyrocompPython.cmake)  # the Python package as an install component
include(cmake/GyrocompPackage.cmake)  # cpack: the .deb

if(GYROCOMP_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(GYROCOMP_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()

# Last, once every target exists: test flags and precompiled headers.
gyrocomp_finish_targets()
