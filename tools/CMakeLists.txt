# `corca sweep`'s parts, a library of their own so that the unit tests reach them.
file(GLOB CORCA_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corca/sweep/*.cpp)
add_library(corca_sweep STATIC ${CORCA_SWEEP_SOURCES})
target_link_libraries(corca_sweep PUBLIC corca_flags corca_io)
corca_layer(sweep TARGET corca_sweep SOURCES tools/corca/sweep)
corca_unity(corca_sweep)

# The command line. Everything but main() is a library so the tests can link what they exercise;
# what the DDS processes share with it lives in io/ (the instance, io/flags, io/process).
file(GLOB CORCA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corca/*.cpp)
list(REMOVE_ITEM CORCA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/corca/main.cpp)

# The replay viewer page is edited as HTML and compiled into the binary.
set(CORCA_VIEWER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/tools/corca/replay_viewer_html.h)
add_custom_command(
  OUTPUT ${CORCA_VIEWER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/corca/replay_viewer.html
          -DOUT=${CORCA_VIEWER_HEADER} -DNAME=kReplayViewerHtml -P
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corca/replay_viewer.html
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding the replay viewer page")

add_library(corca_app STATIC ${CORCA_APP_SOURCES} ${CORCA_VIEWER_HEADER})
target_include_directories(corca_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# `corca launch` needs only the DDS processes' flags: it starts the processes, it joins no bus.
target_link_libraries(
  corca_app
  PUBLIC corca_config corca_flags corca_map corca_plan corca_proto corca_sweep CLI11::CLI11
  PRIVATE corca_dds_flags corca_engine corca_io corca_process corca_protocol PkgConfig::CAIRO
          spdlog::spdlog)
# Its own files one by one, not the folder: tools/corca/sweep/ is the layer below it.
file(GLOB CORCA_APP_FILES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/corca/*.h ${CMAKE_CURRENT_SOURCE_DIR}/corca/*.cpp)
corca_unity(corca_app)
corca_layer(app TARGET corca_app SOURCES ${CORCA_APP_FILES} GENERATED tools/corca/replay_viewer_html.h)
# `corca report` runs tools/report/report.py from this source tree unless told otherwise.
target_compile_definitions(corca_app PRIVATE CORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(corca corca/main.cpp)
target_link_libraries(corca PRIVATE corca_app)

# An installed corca finds its report script at ../share/corca/report.py, next to itself, and
# its DDS processes next to itself.
install(TARGETS corca RUNTIME DESTINATION bin)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/report/report.py DESTINATION share/corca)

# The namespace testbed's kernel faults (tools/netfault).
add_subdirectory(netfault)
