file(GLOB CORCA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corca/*.cpp)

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

add_executable(corca ${CORCA_CLI_SOURCES} ${CORCA_VIEWER_HEADER})
target_include_directories(corca PRIVATE ${PROJECT_SOURCE_DIR}
                                         ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(corca PRIVATE corca_io CLI11::CLI11 PkgConfig::CAIRO)
# `corca report` runs tools/report/report.py from this source tree unless told otherwise.
target_compile_definitions(corca PRIVATE CORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# An installed corca finds its report script at ../share/corca/report.py, next to itself.
install(TARGETS corca RUNTIME DESTINATION bin)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/report/report.py DESTINATION share/corca)
