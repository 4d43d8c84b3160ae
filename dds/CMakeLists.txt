# The Fast DDS adapter: participants, topics and their QoS, one inbox topic per agent process, and
# the conversions between the core's messages and the IDL types. The only library that knows DDS;
# agent/, coordinator/ and simhost/ are thin processes on top of it.

# The flags every DDS process takes, and the options they fill: no Fast DDS, so that `corca
# launch` passes them on without linking the adapter.
set(CORCA_DDS_FLAGS_FILES dds/bus_options.h dds/bus_flags.h dds/bus_flags.cpp dds/robot_flags.h
                           dds/robot_flags.cpp)
add_library(corca_dds_flags STATIC ${PROJECT_SOURCE_DIR}/dds/bus_flags.cpp
                                   ${PROJECT_SOURCE_DIR}/dds/robot_flags.cpp)
target_link_libraries(corca_dds_flags PUBLIC CLI11::CLI11)
# DDS-Security's names and documents (dds/security_names.h), for `corca keys` and the adapter.
find_package(OpenSSL REQUIRED)
list(APPEND CORCA_DDS_FLAGS_FILES dds/security_names.h dds/security_names.cpp)
target_sources(corca_dds_flags PRIVATE ${PROJECT_SOURCE_DIR}/dds/security_names.cpp)
target_link_libraries(corca_dds_flags PUBLIC OpenSSL::Crypto)
corca_layer(dds_flags TARGET corca_dds_flags SOURCES ${CORCA_DDS_FLAGS_FILES})
corca_unity(corca_dds_flags)

file(GLOB CORCA_DDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CORCA_DDS_SOURCES ${PROJECT_SOURCE_DIR}/dds/bus_flags.cpp
     ${PROJECT_SOURCE_DIR}/dds/robot_flags.cpp)
list(REMOVE_ITEM CORCA_DDS_SOURCES ${PROJECT_SOURCE_DIR}/dds/security_names.cpp)
add_library(corca_dds STATIC ${CORCA_DDS_SOURCES})
# spdlog is PUBLIC: every DDS process logs through the logger that process_main sets up.
target_link_libraries(
  corca_dds
  PUBLIC corca_dds_flags corca_faults corca_idl corca_proto corca_map corca_membership corca_plan
         corca_process corca_protocol corca_realtime corca_world spdlog::spdlog
  PRIVATE corca_io)
# The ROS 2 robot interface (robot_link.h, base_link.h): its types and its pure pose rules.
target_link_libraries(corca_dds PUBLIC corca_robot PRIVATE corca_ros_idl)
corca_layer(dds TARGET corca_dds SOURCES dds)
corca_unity(corca_dds)
