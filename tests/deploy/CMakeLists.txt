# The package's tests (issue 23; docs/deploy.md, "Tests"), the `deploy` set: they install the
# build, so they run in a tree whose programs and libraries are all built (CI's build-ci).
#   deploy.consumer    find_package(corca) from an install prefix: a project of its own builds
#                      and runs against corca::map, corca::io and corca::dds
#   deploy.exec_start  each systemd unit's ExecStart line with missing, malformed and good confs
#   deploy.units       systemd-analyze verify on the installed units (offline, --root)
#   deploy.package     cpack: corca_<version>_amd64.deb, its dependencies and contents
#   deploy.deb         that .deb installed with apt-get into a clean Debian 12 root (root,
#                      debootstrap and the Debian mirror once per machine, then cached)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(CORCA_DEPLOY_WORK ${CMAKE_CURRENT_BINARY_DIR})
# Where deploy.deb keeps its debootstrapped root between runs: outside every clone, so that a
# machine makes it once.
set(CORCA_TESTROOT_CACHE /var/cache/corca-testroot CACHE PATH
    "Cache of the clean Debian 12 root of the deploy.deb test")

add_test(NAME deploy.consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CORCA_DEPLOY_WORK}/consumer)
add_test(NAME deploy.exec_start
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/exec_start_test.py
                 ${PROJECT_SOURCE_DIR}/deploy/systemd ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${CORCA_DEPLOY_WORK}/exec_start)
add_test(NAME deploy.units COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/units_test.sh ${CMAKE_BINARY_DIR}
                                   ${CORCA_DEPLOY_WORK}/units)
add_test(NAME deploy.package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR}
                 ${CORCA_DEPLOY_WORK}/package ${PROJECT_VERSION})
add_test(NAME deploy.deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh
                 ${CORCA_DEPLOY_WORK}/package/corca_${PROJECT_VERSION}_amd64.deb
                 ${CORCA_TESTROOT_CACHE})
set_tests_properties(deploy.package PROPERTIES FIXTURES_SETUP corca_deb)
# They install the build tree (its install_manifest.txt) while the layer probes build it.
set_tests_properties(deploy.consumer deploy.units deploy.package PROPERTIES RESOURCE_LOCK
                                                                            corca_build_tree)
# COST: started early; a machine's first run makes the root and fetches the packages.
set_tests_properties(deploy.deb PROPERTIES FIXTURES_REQUIRED corca_deb TIMEOUT 1800 COST 40)
set_tests_properties(deploy.consumer deploy.exec_start deploy.units deploy.package deploy.deb
                     PROPERTIES LABELS deploy)

# Hosts as network namespaces (issue 23 item 3, issue 22 item 2; deploy/testbed): each case makes
# its own testbed, named after its process, so they run beside each other and beside the rest.
#   deploy.testbed_lockstep  three hosts: the lock-step fleet's record and result are corca run's
#   deploy.testbed_wall      four hosts: a wall-clock fleet across them, solved, 0 contacts, also
#                            under the kernel's faults
#   deploy.testbed_netfault  the kernel's drop and delay (nftables, NFQUEUE) between two hosts,
#                            measured by a probe, and a lock-step fleet through them unchanged
foreach(case lockstep wall netfault)
  add_test(NAME deploy.testbed_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/testbed_test.sh ${case}
                   ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR}
                   ${CORCA_DEPLOY_WORK}/testbed_${case})
  set_tests_properties(deploy.testbed_${case} PROPERTIES LABELS deploy TIMEOUT 180)
endforeach()
