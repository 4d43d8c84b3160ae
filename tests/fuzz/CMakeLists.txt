# libFuzzer targets for the readers of every file format corca takes (issue 24, item 2), built
# apart from the main tree with clang (-fsanitize=fuzzer,address,undefined) by tools/fuzz.sh,
# which also runs them. Each target compiles only the sources its reader needs, so a build stays
# short; not part of CI yet.
cmake_minimum_required(VERSION 3.22)
project(corca_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (tools/fuzz.sh sets CXX=clang++-14)")
endif()
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)

# Generated as the main build does: "proto/x.pb.h" (the imports) and "io/proto/x.pb.h" (the code).
set(GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${GEN}/proto ${GEN}/io)
file(CREATE_LINK ${GEN}/proto ${GEN}/io/proto SYMBOLIC)
set(PROTO_SOURCES "")
foreach(name config scenario record)
  add_custom_command(
    OUTPUT ${GEN}/proto/${name}.pb.cc ${GEN}/proto/${name}.pb.h
    COMMAND protobuf::protoc --cpp_out=${GEN} -I${ROOT}/io ${ROOT}/io/proto/${name}.proto
    DEPENDS ${ROOT}/io/proto/${name}.proto)
  list(APPEND PROTO_SOURCES ${GEN}/proto/${name}.pb.cc)
endforeach()

set(FLAGS -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_library(fuzz_readers STATIC
  ${ROOT}/common/map/grid.cpp ${ROOT}/common/map/movingai.cpp ${ROOT}/common/map/validate.cpp
  ${ROOT}/common/config/params.cpp ${ROOT}/common/config/param_table.cpp
  ${ROOT}/io/input_file.cpp ${ROOT}/io/output_file.cpp ${ROOT}/io/map_files.cpp
  ${ROOT}/io/config_io.cpp ${ROOT}/io/record_io.cpp ${PROTO_SOURCES})
target_include_directories(fuzz_readers PUBLIC ${ROOT} ${GEN})
target_compile_definitions(fuzz_readers PUBLIC CORCA_VERSION="fuzz")
target_compile_options(fuzz_readers PUBLIC -g -O1 -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(fuzz_readers PUBLIC Eigen3::Eigen protobuf::libprotobuf)
# The generated code is not ours to sanitize for undefined behaviour.
set_source_files_properties(${PROTO_SOURCES} PROPERTIES COMPILE_OPTIONS "-fno-sanitize=undefined")

foreach(target map scen scenario config record)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE ${FLAGS})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${target} PRIVATE fuzz_readers)
endforeach()
