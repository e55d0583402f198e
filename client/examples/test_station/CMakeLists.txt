# A test-station program built against the installed gyrocomp package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/opt/gyrocomp && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(gyrocomp_test_station LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gyrocomp 0.1 CONFIG REQUIRED COMPONENTS client)

add_executable(test_station test_station.cc)
target_link_libraries(test_station PRIVATE gyrocomp::client)
