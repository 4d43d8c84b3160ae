# corca-netfault-delay: the kernel's latency for hosts as network namespaces (issue 22 item 2;
# deploy/testbed/netfault.sh). A tool of the testbed, not of a fleet: not installed nor packaged.
# libnetfilter_queue is Debian's libnetfilter-queue-dev (scripts/setup.sh).
pkg_check_modules(NETFILTER_QUEUE REQUIRED IMPORTED_TARGET libnetfilter_queue)
add_executable(corca-netfault-delay netfault_delay.cpp)
target_link_libraries(corca-netfault-delay PRIVATE PkgConfig::NETFILTER_QUEUE CLI11::CLI11)
corca_layer(netfault TARGET corca-netfault-delay SOURCES tools/netfault)
