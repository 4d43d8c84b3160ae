# A project of its own that uses an installed corca (tests/deploy/CMakeLists.txt builds it against
# an install prefix): find_package(corca) and the exported corca::<layer> targets, with no path
# into corca's tree.
cmake_minimum_required(VERSION 3.22)
project(corca_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(corca 0.1 REQUIRED COMPONENTS core io dds)

# The pure core alone.
add_executable(consumer_core core_main.cpp)
target_link_libraries(consumer_core PRIVATE corca::map)
# A map file through io, and the DDS adapter linked in (Fast DDS, spdlog found by the package).
add_executable(consumer_io io_main.cpp)
target_link_libraries(consumer_io PRIVATE corca::io corca::dds)
