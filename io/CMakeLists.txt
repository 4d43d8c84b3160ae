# Files on disk: Protobuf schemas (config, scenario, plan, result, record) and the loaders that
# turn files into core types. Not pure, by design: this is where the core meets the filesystem.
file(GLOB CORCA_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/*.proto)
file(GLOB CORCA_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

add_library(corca_proto STATIC ${CORCA_PROTOS})
target_link_libraries(corca_proto PUBLIC protobuf::libprotobuf)
target_include_directories(corca_proto PUBLIC ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET corca_proto LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
# Generated code is not ours to warn about.
target_compile_options(corca_proto PRIVATE -Wno-error -w)

add_library(corca_io STATIC ${CORCA_IO_SOURCES})
target_link_libraries(corca_io PUBLIC corca_core corca_proto spdlog::spdlog)

add_subdirectory(process)
add_subdirectory(flags)
