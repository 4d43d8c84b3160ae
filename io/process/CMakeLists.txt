# What every corca program does around its work: the documented exit codes and SIGINT/SIGTERM
# as a stop request. Shared by the CLI and the DDS processes; depends on nothing of corca.
add_library(corca_process STATIC stop_signals.cpp)
corca_layer(process TARGET corca_process SOURCES io/process)
