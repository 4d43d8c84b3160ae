# The command line. Everything but main() is a library so the coordinator can reuse the
# instance loading, parameter flags and planning exactly as `corca run` does them.
file(GLOB CORCA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corca/*.cpp)
list(REMOVE_ITEM CORCA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/corca/main.cpp)
add_library(corca_app STATIC ${CORCA_APP_SOURCES})
target_include_directories(corca_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corca_app PUBLIC corca_io corca_dds CLI11::CLI11 PkgConfig::CAIRO)

add_executable(corca corca/main.cpp)
target_link_libraries(corca PRIVATE corca_app)
