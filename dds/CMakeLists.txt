# The Fast DDS adapter: participants, topics and their QoS, the addressing filter, and the
# conversions between the core's messages and the IDL types. The only library that knows DDS;
# agent/, coordinator/ and simhost/ are thin processes on top of it.
file(GLOB CORCA_DDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(corca_dds STATIC ${CORCA_DDS_SOURCES})
target_include_directories(corca_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corca_dds PUBLIC corca_idl corca_io corca_process CLI11::CLI11)
