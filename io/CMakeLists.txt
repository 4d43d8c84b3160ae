# Files on disk: Protobuf schemas (config, scenario, plan, result, record) and the loaders that
# turn files into core types. Not pure, by design: this is where the core meets the filesystem.
# Exit codes and signals come first: they depend on nothing, and every layer above may use them.
add_subdirectory(process)

file(GLOB CORCA_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/*.proto)
file(GLOB CORCA_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The generated headers are included as "io/proto/<name>.pb.h", and include each other as
# "proto/<name>.pb.h" (the imports of the .proto files), so the include root links the one
# spelling to the output folder and the output's parent serves the other.
set(CORCA_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR})
set(CORCA_PROTO_ROOT ${CORCA_INCLUDE_ROOT}/proto)
file(MAKE_DIRECTORY ${CORCA_PROTO_OUT}/proto ${CORCA_PROTO_ROOT}/io)
file(CREATE_LINK ${CORCA_PROTO_OUT}/proto ${CORCA_PROTO_ROOT}/io/proto SYMBOLIC)

add_library(corca_proto STATIC ${CORCA_PROTOS})
target_link_libraries(corca_proto PUBLIC protobuf::libprotobuf)
target_include_directories(corca_proto PUBLIC ${CORCA_PROTO_ROOT} ${CORCA_PROTO_OUT})
protobuf_generate(TARGET corca_proto LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CORCA_PROTO_OUT})
# Generated code is not ours to warn about.
target_compile_options(corca_proto PRIVATE -Wno-error -w)
corca_layer(proto TARGET corca_proto GENERATED io/proto proto)

add_library(corca_io STATIC ${CORCA_IO_SOURCES})
target_link_libraries(corca_io PUBLIC corca_config corca_engine corca_map corca_plan
                                      corca_protocol corca_world corca_proto)
# Its own files one by one, not the folder: io/process/ and io/flags/ are layers of their own.
file(GLOB CORCA_IO_FILES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
corca_layer(io TARGET corca_io SOURCES ${CORCA_IO_FILES})
corca_unity(corca_io)

add_subdirectory(flags)
