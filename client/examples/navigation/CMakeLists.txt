# A navigation-software program built against the installed gyrocomp
# package; it runs offline from a model file and needs only gyrocomp::local
# (no gRPC).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/opt/gyrocomp && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(gyrocomp_navigation LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gyrocomp 0.1 CONFIG REQUIRED COMPONENTS local)

add_executable(navigation navigation.cc)
target_link_libraries(navigation PRIVATE gyrocomp::local)
