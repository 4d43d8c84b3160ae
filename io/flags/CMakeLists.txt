# The flags shared by corca and the DDS processes: every run parameter (made from
# common/config/param_table.h), the instance, and what a usage error is. The only part of io/ that
# knows CLI11.
add_library(corca_flags STATIC param_flags.cpp instance_flags.cpp output_flags.cpp)
target_link_libraries(corca_flags PUBLIC corca_io corca_process CLI11::CLI11)
corca_layer(flags TARGET corca_flags SOURCES io/flags)
corca_unity(corca_flags)
