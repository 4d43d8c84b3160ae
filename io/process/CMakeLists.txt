# What every corca program does around its work: the documented exit codes and SIGINT/SIGTERM
# as a stop request. Shared by the CLI and the DDS processes; depends on nothing of corca.
add_library(corca_process STATIC stop_signals.cpp)
target_include_directories(corca_process PUBLIC ${PROJECT_SOURCE_DIR})
