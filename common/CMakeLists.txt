# The pure algorithm core: no I/O, no clocks, no globals. Everything that touches files,
# processes or the network lives in io/, dds/, tools/, agent/, coordinator/ or simhost/.
#
# One library per module, declared bottom up: a module links only modules above this line
# (cmake/CorcaLayers.cmake), PUBLIC what its headers include, PRIVATE what only its sources do.
corca_module(geometry PUBLIC Eigen3::Eigen)
corca_module(random)
corca_module(config)
corca_module(map PUBLIC geometry PRIVATE random)
corca_module(protocol PUBLIC geometry)
corca_module(orca PUBLIC config geometry map)
corca_module(planning PUBLIC geometry map)
corca_module(corridors PUBLIC map)
corca_module(mapf PUBLIC geometry map random PRIVATE planning)
corca_module(world PUBLIC config corridors map orca)
corca_module(plan PUBLIC corridors geometry map mapf world PRIVATE config planning)
corca_module(fallback PUBLIC map protocol world PRIVATE mapf)
corca_module(policy PUBLIC config fallback orca plan planning protocol world)
corca_module(faults PRIVATE random)
corca_module(realtime PUBLIC geometry protocol)
corca_module(intake PUBLIC geometry map protocol)
corca_module(engine PUBLIC config faults geometry map orca plan policy protocol realtime world)
corca_module(membership)
corca_module(kinematics PUBLIC geometry map orca PRIVATE random)
corca_module(robot)

# Every module, for what uses the whole core (the unit tests).
add_library(corca_core INTERFACE)
get_property(CORCA_MODULES GLOBAL PROPERTY CORCA_MODULES)
list(TRANSFORM CORCA_MODULES PREPEND corca_ OUTPUT_VARIABLE CORCA_MODULE_TARGETS)
target_link_libraries(corca_core INTERFACE ${CORCA_MODULE_TARGETS})
corca_layer(core TARGET corca_core)
