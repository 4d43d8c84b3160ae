add_executable(corca-simhost main.cpp sim_host.cpp wall_world.cpp simhost_conf.cpp)
target_link_libraries(corca-simhost PRIVATE corca_dds corca_config corca_engine corca_intake corca_io corca_kinematics
                                            corca_realtime)
corca_unity(corca-simhost)
corca_layer(simhost TARGET corca-simhost SOURCES simhost)
install(TARGETS corca-simhost RUNTIME DESTINATION bin)
