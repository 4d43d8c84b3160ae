add_executable(corca-simhost main.cpp sim_host.cpp)
target_link_libraries(corca-simhost PRIVATE corca_dds)
install(TARGETS corca-simhost RUNTIME DESTINATION bin)
