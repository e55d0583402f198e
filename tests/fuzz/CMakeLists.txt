# libFuzzer targets (clang with -fsanitize=fuzzer), built only with
# -DGYROCOMP_FUZZ=ON in a clang sanitizer build (scripts/sanitize), and the
# seed corpus generator. Corpora: tests/fuzz/corpus/<target>/; inputs that
# once crashed a target: tests/fuzz/regressions/<target>/. Each target runs
# every seed and regression input once as a ctest test (fuzz.<target>.inputs).
set(fuzz_deps_csv_reader gyrocomp_core)
set(fuzz_deps_model_codec gyrocomp_core)
set(fuzz_deps_export_file gyrocomp_core)
set(fuzz_deps_request_convert gyrocomp_engine gyrocomp_proto)
foreach(name csv_reader model_codec export_file request_convert)
  set(extra_srcs)
  if(name STREQUAL "request_convert")
    # The conversion file alone, not the whole gRPC service library.
    set(extra_srcs ${PROJECT_SOURCE_DIR}/server/rpc/proto_convert.cc)
  endif()
  add_executable(${name}_fuzz ${name}_fuzz.cc ${extra_srcs})
  target_link_libraries(${name}_fuzz PRIVATE ${fuzz_deps_${name}})
  target_include_directories(${name}_fuzz PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*
       ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  add_test(NAME fuzz.${name}.inputs COMMAND ${name}_fuzz ${inputs})
endforeach()

add_executable(make_seed_corpus make_seed_corpus.cc)
target_link_libraries(make_seed_corpus PRIVATE gyrocomp_core gyrocomp_proto
                      gyrocomp_testutil)
target_include_directories(make_seed_corpus PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
