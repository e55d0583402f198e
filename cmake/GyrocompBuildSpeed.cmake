# Build time for a cold CI run (docs/RELIABILITY.md, "Time in CI"): a faster
# linker, and precompiled headers (opt-in, -DGYROCOMP_PCH=ON) with the ccache
# settings under which PCH builds hit. Nothing here changes what the code
# does; -DGYROCOMP_LINKER=default gives the default linker.

# Off by default (docs/RELIABILITY.md, "Time in CI"): with GCC it saves about
# a third of a gRPC/GoogleTest-heavy translation unit, but each .gch costs one
# to two units to build and is 50-280 MB (in the build tree and in ccache);
# with clang, ccache 4.7 (bookworm) cannot reuse a .pch, nor anything
# compiled with one, from another checkout (the paths after -Xclang stay
# absolute and the .pch records them), so a warm CI run of the sanitizer
# trees would compile everything again.
option(GYROCOMP_PCH "Precompile the standard, abseil, GoogleTest and gRPC/protobuf headers" OFF)
set(GYROCOMP_PCH_MIN_SOURCES 3 CACHE STRING
    "Only targets with at least this many .cc files get a PCH (building one costs 1-3 TUs)")
set(GYROCOMP_LINKER auto CACHE STRING "Linker: auto (mold, else lld, else default), mold, lld, default")
# Compile options for the test code only: the targets defined under tests/
# except the fuzz targets (tests/fuzz), after the tree's own flags. The ASan
# tree passes -O0 and drops the fuzzers' coverage instrumentation, which no
# fuzz target links (scripts/sanitize): its test files compile in about two
# thirds of the time; the code under test keeps -O1 and its coverage, and
# ASan/UBSan check unoptimised code as fully.
set(GYROCOMP_TEST_CXX_FLAGS "" CACHE STRING "Extra compile options of the test code (tests/, not tests/fuzz)")

# ccache: run the compiler through it with the sloppiness its manual asks for
# PCH builds (pch_defines,time_macros); the include_file_* ones because a
# fresh clone's headers and the .gch just written are younger than ccache's
# "modified too recently" window. Called from the top-level CMakeLists.txt.
function(gyrocomp_use_ccache)
  find_program(CCACHE_PROGRAM ccache)
  if(NOT CCACHE_PROGRAM)
    return()
  endif()
  if(GYROCOMP_PCH)
    set(CMAKE_CXX_COMPILER_LAUNCHER env
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${CCACHE_PROGRAM} PARENT_SCOPE)
  else()
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM} PARENT_SCOPE)
  endif()
endfunction()

# The linker: -fuse-ld for every target defined after this call (mold links
# the test binaries several times faster than GNU ld; gcc 12 and clang 14
# both take -fuse-ld=mold).
function(gyrocomp_use_fast_linker)
  include(CheckLinkerFlag)
  set(choice ${GYROCOMP_LINKER})
  if(choice STREQUAL "auto")
    set(choice default)
    foreach(candidate mold lld)
      check_linker_flag(CXX -fuse-ld=${candidate} GYROCOMP_HAVE_LD_${candidate})
      if(GYROCOMP_HAVE_LD_${candidate})
        set(choice ${candidate})
        break()
      endif()
    endforeach()
  endif()
  message(STATUS "gyrocomp: linker ${choice}")
  if(NOT choice STREQUAL "default")
    add_link_options(-fuse-ld=${choice})
  endif()
endfunction()

# Header sets, each added only to targets that link the library it belongs
# to (so every header is one the target's code can already reach). All are
# system headers; a change to project code never invalidates a PCH.
set(GYROCOMP_PCH_STD
    <algorithm> <atomic> <chrono> <cstdint> <functional> <map> <memory> <mutex> <optional>
    <string> <string_view> <thread> <utility> <vector>)
set(GYROCOMP_PCH_ABSL <absl/status/status.h> <absl/status/statusor.h> <absl/strings/str_cat.h>)
set(GYROCOMP_PCH_GTEST <gtest/gtest.h> <gmock/gmock.h>)
# What the generated *.pb.h / *.grpc.pb.h include, and the gRPC C++ API.
set(GYROCOMP_PCH_GRPC
    <grpcpp/grpcpp.h>
    <google/protobuf/arena.h> <google/protobuf/arenastring.h> <google/protobuf/io/coded_stream.h>
    <google/protobuf/generated_message_util.h> <google/protobuf/generated_message_reflection.h>
    <google/protobuf/message.h> <google/protobuf/extension_set.h> <google/protobuf/map_entry.h>
    <google/protobuf/map_field_inl.h> <google/protobuf/generated_message_bases.h>
    <google/protobuf/timestamp.pb.h> <google/protobuf/wrappers.pb.h>
    <grpcpp/generic/async_generic_service.h> <grpcpp/support/async_unary_call.h>
    <grpcpp/support/client_callback.h> <grpcpp/support/method_handler.h>
    <grpcpp/impl/codegen/proto_utils.h> <grpcpp/support/stub_options.h>)

# _gyrocomp_links(TARGET OUT): every target TARGET links, directly or through
# others (LINK_LIBRARIES, INTERFACE_LINK_LIBRARIES, $<LINK_ONLY:...>).
function(_gyrocomp_links target out)
  get_property(done GLOBAL PROPERTY _gyrocomp_links_${target} SET)
  if(done)
    get_property(result GLOBAL PROPERTY _gyrocomp_links_${target})
    set(${out} ${result} PARENT_SCOPE)
    return()
  endif()
  set_property(GLOBAL PROPERTY _gyrocomp_links_${target} "")  # cycles end here
  set(result)
  get_target_property(type ${target} TYPE)
  set(props INTERFACE_LINK_LIBRARIES)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(imported ${target} IMPORTED)
    if(NOT imported)
      list(APPEND props LINK_LIBRARIES)
    endif()
  endif()
  foreach(prop ${props})
    get_target_property(deps ${target} ${prop})
    if(NOT deps)
      continue()
    endif()
    foreach(dep ${deps})
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      if(dep MATCHES "^\\$<" OR NOT TARGET ${dep})
        continue()
      endif()
      get_target_property(aliased ${dep} ALIASED_TARGET)
      if(aliased)
        set(dep ${aliased})
      endif()
      list(APPEND result ${dep})
      _gyrocomp_links(${dep} sub)
      list(APPEND result ${sub})
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES result)
  set_property(GLOBAL PROPERTY _gyrocomp_links_${target} "${result}")
  set(${out} ${result} PARENT_SCOPE)
endfunction()

# _gyrocomp_pch(TARGET): the precompiled header of one target, from the sets
# above that its links allow; targets with few sources are left as they are.
function(_gyrocomp_pch target)
  get_target_property(type ${target} TYPE)
  if(NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY)$")
    return()
  endif()
  get_target_property(off ${target} DISABLE_PRECOMPILE_HEADERS)
  get_target_property(own ${target} PRECOMPILE_HEADERS)
  if(off OR own)
    return()
  endif()
  get_target_property(srcs ${target} SOURCES)
  list(FILTER srcs INCLUDE REGEX "\\.(cc|cpp|cxx)$")
  list(LENGTH srcs n)
  if(n LESS GYROCOMP_PCH_MIN_SOURCES)
    return()
  endif()
  _gyrocomp_links(${target} links)
  set(headers ${GYROCOMP_PCH_STD})
  if("absl::status" IN_LIST links)
    list(APPEND headers ${GYROCOMP_PCH_ABSL})
  endif()
  if("GTest::gtest" IN_LIST links OR "GTest::gmock" IN_LIST links)
    list(APPEND headers ${GYROCOMP_PCH_GTEST})
  endif()
  if("gRPC::grpc++" IN_LIST links)
    list(APPEND headers ${GYROCOMP_PCH_GRPC})
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # Without it the .pch records the headers' mtimes, and ccache cannot
    # reuse it (nor anything compiled with it) in another checkout.
    target_compile_options(${target} PRIVATE -Xclang -fno-pch-timestamp)
  endif()
endfunction()

# _gyrocomp_test_flags(TARGET): GYROCOMP_TEST_CXX_FLAGS on a compiled target
# of tests/ outside tests/fuzz.
function(_gyrocomp_test_flags target)
  get_target_property(type ${target} TYPE)
  get_target_property(dir ${target} SOURCE_DIR)
  if(NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY)$"
     OR NOT dir MATCHES "^${PROJECT_SOURCE_DIR}/tests(/|$)"
     OR dir MATCHES "^${PROJECT_SOURCE_DIR}/tests/fuzz(/|$)")
    return()
  endif()
  separate_arguments(flags UNIX_COMMAND "${GYROCOMP_TEST_CXX_FLAGS}")
  target_compile_options(${target} PRIVATE ${flags})
endfunction()

# gyrocomp_finish_targets(): the test flags and the PCH of every target of
# the project (whatever folder defines it, and whoever adds it later).
# Called at the end of the top-level CMakeLists.txt, once every target and
# link exists.
function(gyrocomp_finish_targets)
  set(dirs ${PROJECT_SOURCE_DIR})
  set(count 0)
  while(dirs)
    list(POP_FRONT dirs dir)
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    list(APPEND dirs ${subdirs})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target ${targets})
      if(NOT GYROCOMP_TEST_CXX_FLAGS STREQUAL "")
        _gyrocomp_test_flags(${target})
      endif()
      if(GYROCOMP_PCH)
        _gyrocomp_pch(${target})
        get_target_property(pch ${target} PRECOMPILE_HEADERS)
        if(pch)
          math(EXPR count "${count} + 1")
        endif()
      endif()
    endforeach()
  endwhile()
  if(GYROCOMP_PCH)
    message(STATUS "gyrocomp: precompiled headers for ${count} targets")
  endif()
endfunction()
