# DDS topic types, generated from the IDL by fastddsgen at build time.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(CORCA_IDL ${CMAKE_CURRENT_SOURCE_DIR}/corca_messages.idl)
set(CORCA_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated/idl)
set(CORCA_IDL_SOURCES
    ${CORCA_IDL_OUT}/corca_messages.cxx
    ${CORCA_IDL_OUT}/corca_messagesPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${CORCA_IDL_SOURCES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CORCA_IDL_OUT}
  # No -typeobject: nothing needs type objects (bundles are addressed by one inbox topic per
  # process, dds/participant.h, not by a content filter), and Fast DDS 2.9 can crash building
  # remote type objects concurrently in discovery.
  COMMAND ${FASTDDSGEN} -replace -d ${CORCA_IDL_OUT} ${CORCA_IDL}
  DEPENDS ${CORCA_IDL}
  COMMENT "fastddsgen corca_messages.idl"
  VERBATIM)

add_library(corca_idl STATIC ${CORCA_IDL_SOURCES})
# The output's parent holds nothing but idl/, so it serves as the include root.
target_include_directories(corca_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(corca_idl PUBLIC fastrtps fastcdr)
# Generated code is not ours to warn about (and Fast CDR 1.0.26 trips -Wpedantic in C++20).
target_compile_options(corca_idl PRIVATE -Wno-pedantic -Wno-error -w)
corca_layer(idl TARGET corca_idl GENERATED idl)

# ROS 2's message types (idl/ros2, docs/robot-interface.md) under the DDS type names ROS 2 uses,
# a layer of their own: only the robot interface needs them.
set(CORCA_ROS_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/ros2)
set(CORCA_ROS_IDL_FILES builtin_interfaces std_msgs geometry_msgs nav_msgs)
# Its own root, so that linking corca_idl does not reach these headers.
set(CORCA_ROS_IDL_ROOT ${CMAKE_CURRENT_BINARY_DIR}/ros_generated)
set(CORCA_ROS_IDL_OUT ${CORCA_ROS_IDL_ROOT}/idl/ros2)
set(CORCA_ROS_IDL)
set(CORCA_ROS_IDL_SOURCES)
foreach(name IN LISTS CORCA_ROS_IDL_FILES)
  list(APPEND CORCA_ROS_IDL ${CORCA_ROS_IDL_DIR}/${name}.idl)
  list(APPEND CORCA_ROS_IDL_SOURCES ${CORCA_ROS_IDL_OUT}/${name}.cxx
       ${CORCA_ROS_IDL_OUT}/${name}PubSubTypes.cxx)
endforeach()
add_custom_command(
  OUTPUT ${CORCA_ROS_IDL_SOURCES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CORCA_ROS_IDL_OUT}
  COMMAND ${FASTDDSGEN} -replace -I ${CORCA_ROS_IDL_DIR} -d ${CORCA_ROS_IDL_OUT} ${CORCA_ROS_IDL}
  DEPENDS ${CORCA_ROS_IDL}
  COMMENT "fastddsgen idl/ros2"
  VERBATIM)
add_library(corca_ros_idl STATIC ${CORCA_ROS_IDL_SOURCES})
target_include_directories(corca_ros_idl PUBLIC ${CORCA_ROS_IDL_ROOT})
target_link_libraries(corca_ros_idl PUBLIC fastrtps fastcdr)
target_compile_options(corca_ros_idl PRIVATE -Wno-pedantic -Wno-error -w)
corca_layer(ros_idl TARGET corca_ros_idl GENERATED idl/ros2)
