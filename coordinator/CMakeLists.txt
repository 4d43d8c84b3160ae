add_executable(corca-coordinator main.cpp coordinator.cpp)
target_link_libraries(corca-coordinator PRIVATE corca_dds corca_flags)
install(TARGETS corca-coordinator RUNTIME DESTINATION bin)
