cmake_minimum_required(VERSION 3.22)
project(corca VERSION 0.1.0 LANGUAGES CXX)

# Results must be reproducible bit for bit: no fused multiply-add contraction, no fast-math.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CORCA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Everything above common/ (io, dds, the CLI, the processes, the tests) compiles as a few large
# translation units: their files share heavy headers (GoogleTest, CLI11, Protobuf, Fast DDS), and
# compiling those once per batch instead of once per file is most of a clean build on two cores.
# The pure core is never batched: its code compiles file by file exactly as written.
option(CORCA_UNITY "Batch the sources above common/ into few translation units" ON)
function(corca_unity target)
  if(CORCA_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

add_compile_options(-Wall -Wextra -Wpedantic -Werror -ffp-contract=off -fno-fast-math)
# Extra compile flags for the modules of common/ alone. CI's sanitizer build compiles everything
# unoptimised but the core (-O1 here): the tests spend their time in the core, and the compile
# time goes to the layers above it (CLI11, Protobuf, Fast DDS and GoogleTest headers).
set(CORCA_CORE_FLAGS "" CACHE STRING "Extra compile flags for the modules of common/ only")
option(CORCA_CORE_PCH "One precompiled header of standard headers for common/ (CI's trees)" OFF)
if(CORCA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # A position-independent executable built with the sanitizers carries close to a million
  # relocations that the loader applies at every start (0.1 CPU-s), and the tests start the
  # binaries hundreds of times: the sanitizer build links fixed-address executables.
  add_link_options(-no-pie)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_compile_definitions(CORCA_VERSION="${PROJECT_VERSION}")

# Each layer's headers are reachable only through its own target (cmake/CorcaLayers.cmake).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(CorcaLayers)

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(io)
add_subdirectory(dds)
add_subdirectory(tools)
add_subdirectory(coordinator)
add_subdirectory(agent)
add_subdirectory(simhost)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

corca_write_layers()

# Installing and packaging (docs/deploy.md): `cmake --install`, find_package(corca), and
# `cmake --build build --target package` for the .deb.
include(CorcaInstall)
include(CorcaPackage)
