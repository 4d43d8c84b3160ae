add_executable(corca-agent main.cpp agent_process.cpp)
target_link_libraries(corca-agent PRIVATE corca_dds corca_engine)
corca_layer(agent TARGET corca-agent SOURCES agent)
install(TARGETS corca-agent RUNTIME DESTINATION bin)
