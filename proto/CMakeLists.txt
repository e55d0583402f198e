# gyrocomp_proto: generated protobuf and gRPC code only (quarantined here).
# Generated headers land in the build tree and are included as
# "gyrocomp/v1/<name>.pb.h" / "gyrocomp/v1/<name>.grpc.pb.h".
set(proto_names samples compensation registry server_info monitoring)
set(proto_root ${CMAKE_CURRENT_SOURCE_DIR})
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR})
set(gen_srcs)
# protoc (C++ and gRPC) for one .proto under proto_root, named without
# ".proto"; the generated sources are appended to gen_srcs.
function(gyrocomp_protoc name)
  set(src ${proto_root}/${name}.proto)
  set(out ${gen_dir}/${name})
  add_custom_command(
    OUTPUT ${out}.pb.cc ${out}.pb.h ${out}.grpc.pb.cc ${out}.grpc.pb.h
    COMMAND protobuf::protoc
      --proto_path=${proto_root}
      --cpp_out=${gen_dir}
      --grpc_out=${gen_dir}
      --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
      ${src}
    DEPENDS ${src} ${ARGN}
    COMMENT "protoc ${name}.proto"
    VERBATIM)
  set(gen_srcs ${gen_srcs} ${out}.pb.cc ${out}.grpc.pb.cc PARENT_SCOPE)
endfunction()

foreach(name ${proto_names})
  gyrocomp_protoc(gyrocomp/v1/${name} ${proto_root}/gyrocomp/v1/samples.proto)
endforeach()
# The standard health protocol, for the client side of health checks.
gyrocomp_protoc(grpc/health/v1/health)

add_library(gyrocomp_proto STATIC ${gen_srcs})
target_include_directories(gyrocomp_proto PUBLIC ${gen_dir})
target_link_libraries(gyrocomp_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
set_target_properties(gyrocomp_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The .proto sources, for code generators of other languages (tests/server).
set(GYROCOMP_PROTO_ROOT ${proto_root} CACHE INTERNAL "gyrocomp .proto root")
set(GYROCOMP_PROTO_FILES
    ${proto_root}/gyrocomp/v1/samples.proto
    ${proto_root}/gyrocomp/v1/compensation.proto
    ${proto_root}/gyrocomp/v1/registry.proto
    ${proto_root}/gyrocomp/v1/server_info.proto
    CACHE INTERNAL "gyrocomp .proto files")

# gyrocomp_proto_samples: records and sample batches as SampleBatch messages
# (proto/convert/), for every sender.
add_library(gyrocomp_proto_samples STATIC ${CMAKE_CURRENT_SOURCE_DIR}/convert/sample_batch_proto.cc)
target_link_libraries(gyrocomp_proto_samples PUBLIC gyrocomp_proto gyrocomp_data gyrocomp_local)
target_include_directories(gyrocomp_proto_samples PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_options(gyrocomp_proto_samples PRIVATE ${GYROCOMP_WARNINGS})
set_target_properties(gyrocomp_proto_samples PROPERTIES POSITION_INDEPENDENT_CODE ON)
