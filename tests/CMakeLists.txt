include(GoogleTest)

# The sets of tests this build builds and registers. CI (scripts/test.sh) runs the unit tests in
# a build with the sanitizers and the tests that start the programs (cli, dds, browser, layers)
# in one without them; every other build has all of them. A test binary of a set left out is
# still a target (the layers stay whole), but not built by default nor registered.
set(CORCA_TESTS "unit;cli;dds;browser;layers" CACHE STRING "Test sets to build and register")
function(corca_test_set target set)
  if(NOT "${set}" IN_LIST CORCA_TESTS)
    set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endfunction()

# Fast DDS 2.9 frees a reader it allocated as a larger type (RTPSReader's destructor), which
# AddressSanitizer reports as a new-delete type mismatch in every process that leaves a domain:
# that one check is off for the tests that start DDS processes, every other one stays on.
set(CORCA_DDS_TEST_ENV "")
if(CORCA_SANITIZE)
  set(CORCA_DDS_TEST_ENV ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:new_delete_type_mismatch=0")
endif()

# One binary for every unit test keeps link time low on a 2-core machine.
file(GLOB CORCA_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(corca_unit_tests ${CORCA_UNIT_TESTS})
target_link_libraries(corca_unit_tests PRIVATE corca_core corca_io corca_sweep GTest::gtest_main)
# DDS-Security's names and documents (tests/unit/security_names_test.cpp): no Fast DDS.
target_link_libraries(corca_unit_tests PRIVATE corca_dds_flags)
corca_layer(unit_tests TARGET corca_unit_tests SOURCES tests/unit)
corca_unity(corca_unit_tests)
# Two tests hold a rule against a brute-force oracle over many random cases: they compile with the
# core's flags, or in the unoptimised sanitizer build their oracles take most of the unit tests'
# time.
if(CORCA_CORE_FLAGS)
  set_source_files_properties(unit/linear_program_test.cpp unit/line_of_sight_test.cpp
                              PROPERTIES COMPILE_OPTIONS "${CORCA_CORE_FLAGS}")
endif()
target_compile_definitions(corca_unit_tests PRIVATE CORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
corca_test_set(corca_unit_tests unit)
# CORCA_UNIT_SHARDS > 0 registers the unit tests as that many ctest tests (GoogleTest's shards)
# instead of one per test: each start of the sanitizer build's binary costs about as much as the
# average unit test itself, so CI runs few processes; every unit test runs either way.
set(CORCA_UNIT_SHARDS 0 CACHE STRING "Register the unit tests as this many shards (0: one per test)")
if("unit" IN_LIST CORCA_TESTS AND CORCA_UNIT_SHARDS GREATER 0)
  foreach(shard RANGE 1 ${CORCA_UNIT_SHARDS})
    math(EXPR index "${shard} - 1")
    set(test unit.shard-${shard}-of-${CORCA_UNIT_SHARDS})
    add_test(NAME ${test} COMMAND corca_unit_tests)
    # TIMEOUT: a shard holds some 40 tests, slow ones among them on a loaded machine.
    set_tests_properties(
      ${test} PROPERTIES LABELS unit TIMEOUT 900 ENVIRONMENT
                         "GTEST_TOTAL_SHARDS=${CORCA_UNIT_SHARDS};GTEST_SHARD_INDEX=${index}")
  endforeach()
elseif("unit" IN_LIST CORCA_TESTS)
  gtest_discover_tests(corca_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()

# Command-line tests run the real `corca` binary on real (and deliberately broken) files.
file(GLOB CORCA_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
if(CORCA_CLI_TESTS)
  add_executable(corca_cli_tests ${CORCA_CLI_TESTS})
  target_link_libraries(corca_cli_tests PRIVATE GTest::gtest_main)
  corca_layer(cli_tests TARGET corca_cli_tests SOURCES tests/cli)
  corca_unity(corca_cli_tests)
  target_compile_definitions(corca_cli_tests PRIVATE CORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     CORCA_BIN="$<TARGET_FILE:corca>")
  add_dependencies(corca_cli_tests corca)
  # `corca launch` and `sweep --runtime dds` start DDS processes: see CORCA_DDS_TEST_ENV above.
  corca_test_set(corca_cli_tests cli)
  if("cli" IN_LIST CORCA_TESTS)
    gtest_discover_tests(corca_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli
                                                                         ${CORCA_DDS_TEST_ENV})
  endif()
endif()

# DDS topic types: the generated code builds and carries the core's values exactly.
file(GLOB CORCA_DDS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dds/*_test.cpp)
if(CORCA_DDS_TESTS)
  add_executable(corca_dds_tests ${CORCA_DDS_TESTS})
  # corca_ros_idl, corca_robot, corca_dds: the ROS 2 robot interface (tests/dds/ros_*_test.cpp).
  target_link_libraries(corca_dds_tests PRIVATE corca_idl corca_ros_idl corca_robot corca_dds
                                                GTest::gtest_main)
  corca_layer(dds_tests TARGET corca_dds_tests SOURCES tests/dds)
  corca_test_set(corca_dds_tests dds)
  if("dds" IN_LIST CORCA_TESTS)
    # The robot link's tests start Fast DDS participants: see CORCA_DDS_TEST_ENV above.
    gtest_discover_tests(corca_dds_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS dds
                                                                        ${CORCA_DDS_TEST_ENV})
  endif()
endif()

# DDS integration: the real coordinator, sim host and agent processes over Fast DDS (launch
# equals run, lost and late processes, startup errors). Each test has its own DDS domain
# (150-230), so `ctest -j` runs them side by side.
file(GLOB CORCA_DDS_INTEGRATION_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/dds_integration/*_test.cpp)
if(CORCA_DDS_INTEGRATION_TESTS)
  add_executable(corca_dds_integration_tests ${CORCA_DDS_INTEGRATION_TESTS})
  target_link_libraries(corca_dds_integration_tests PRIVATE corca_io GTest::gtest_main)
  corca_layer(dds_integration_tests TARGET corca_dds_integration_tests
              SOURCES tests/dds_integration)
  corca_unity(corca_dds_integration_tests)
  target_compile_definitions(
    corca_dds_integration_tests
    PRIVATE CORCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CORCA_BIN="$<TARGET_FILE:corca>"
            CORCA_AGENT_BIN="$<TARGET_FILE:corca-agent>"
            CORCA_SIMHOST_BIN="$<TARGET_FILE:corca-simhost>"
            CORCA_COORDINATOR_BIN="$<TARGET_FILE:corca-coordinator>")
  add_dependencies(corca_dds_integration_tests corca corca-agent corca-simhost corca-coordinator)
  # A rogue holder of an agent's certificate (tests/dds/security_rogue.cpp, security_test.cpp).
  add_executable(corca_security_rogue ${CMAKE_CURRENT_SOURCE_DIR}/dds/security_rogue.cpp)
  target_link_libraries(corca_security_rogue PRIVATE corca_dds corca_idl)
  corca_test_set(corca_security_rogue dds)
  add_dependencies(corca_dds_integration_tests corca_security_rogue)
  target_compile_definitions(corca_dds_integration_tests
                             PRIVATE CORCA_ROGUE_BIN="$<TARGET_FILE:corca_security_rogue>")
  # COST: started first, so that these long runs are not what the suite ends waiting for.
  corca_test_set(corca_dds_integration_tests dds)
  if("dds" IN_LIST CORCA_TESTS)
    gtest_discover_tests(corca_dds_integration_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS dds TIMEOUT 150 COST 30 ${CORCA_DDS_TEST_ENV})
  endif()
endif()

# The replay viewer in a real headless browser: Debian's chromium driven by puppeteer-core
# (tests/browser, installed by scripts/setup.sh). Fails, never skips, when either is missing.
if("browser" IN_LIST CORCA_TESTS)
  add_test(NAME browser.replay
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run_replay_test.sh $<TARGET_FILE:corca>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(browser.replay PROPERTIES LABELS browser TIMEOUT 180)
endif()

# The layers (cmake/CorcaLayers.cmake): every #include of the tree points down the declared
# graph, and the checker itself fails on an include that points up or sideways.
if("layers" IN_LIST CORCA_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME layers.includes
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py --layers
                   ${CMAKE_BINARY_DIR}/layers.json --root ${PROJECT_SOURCE_DIR})
  add_test(NAME layers.checker_self_test
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py --self-test)
  set_tests_properties(layers.includes layers.checker_self_test PROPERTIES LABELS layers)
  add_subdirectory(layers)
endif()

# Interoperation with another DDS: a robot base on Cyclone DDS against a RobotLink on Fast DDS
# (tests of the dds set: they start processes).
if("dds" IN_LIST CORCA_TESTS)
  add_subdirectory(interop)
endif()

# The libFuzzer targets (tests/fuzz) are built apart with clang by tools/fuzz.sh; here their
# sources only get a layer, so that the include check holds them to the readers they fuzz.
add_library(corca_fuzz_sources INTERFACE)
target_link_libraries(corca_fuzz_sources INTERFACE corca_io)
corca_layer(fuzz TARGET corca_fuzz_sources SOURCES tests/fuzz)

# The package (tests/deploy): install(), find_package(corca), the .deb and the systemd units. Not
# in the default sets: it installs the whole build and, once per machine, makes a Debian root.
# Its consumer project builds against an installed corca, not this tree; it is a layer here so
# that the include check holds it to what it links there (corca::map, corca::io, corca::dds).
add_library(corca_deploy_consumer INTERFACE)
target_link_libraries(corca_deploy_consumer INTERFACE corca_map corca_io corca_dds)
corca_layer(deploy_consumer TARGET corca_deploy_consumer SOURCES tests/deploy/consumer)
if("deploy" IN_LIST CORCA_TESTS)
  add_subdirectory(deploy)
endif()
