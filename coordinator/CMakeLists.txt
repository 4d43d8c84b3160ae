add_executable(corca-coordinator main.cpp coordinator.cpp)
target_link_libraries(corca-coordinator PRIVATE corca_dds corca_flags corca_io)
corca_layer(coordinator TARGET corca-coordinator SOURCES coordinator)
install(TARGETS corca-coordinator RUNTIME DESTINATION bin)
