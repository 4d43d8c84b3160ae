# Compile probes for the include roots (cmake/CorcaLayers.cmake): a target reaches the headers
# of what it links and of their PUBLIC dependencies, and nothing else. Each probe is one
# generated source (in the build tree, so the layer check does not scan it) compiled with one
# target's usage requirements by building it at test time. A probe with MISSING must fail on
# exactly that header; the others must compile.
set(CORCA_PROBE_DIR ${CMAKE_CURRENT_BINARY_DIR}/probes)

function(corca_include_probe name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "MISSING" "LINKS;INCLUDES;LINES")
  set(text "")
  foreach(header IN LISTS ARG_INCLUDES)
    string(APPEND text "#include \"${header}\"\n")
  endforeach()
  foreach(line IN LISTS ARG_LINES)
    string(APPEND text "${line}\n")
  endforeach()
  set(source ${CORCA_PROBE_DIR}/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "${text}" @ONLY)
  add_library(layers_probe_${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(layers_probe_${name} PRIVATE ${ARG_LINKS})
  set(test layers.compile.${name})
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target
                                layers_probe_${name})
  # One build of the tree at a time.
  set_tests_properties(${test} PROPERTIES LABELS layers RESOURCE_LOCK corca_build_tree)
  if(ARG_MISSING)
    string(REPLACE "." "\\." header "${ARG_MISSING}")
    # GCC: "<header>: No such file or directory"; Clang: "'<header>' file not found".
    set(missing "${header}(: No such file or directory|' file not found)")
    set_tests_properties(${test} PROPERTIES PASS_REGULAR_EXPRESSION "${missing}")
  endif()
endfunction()

corca_include_probe(linked_module LINKS corca_map INCLUDES common/map/grid.h
                    common/geometry/vec2.h)
corca_include_probe(unlinked_module LINKS corca_map INCLUDES common/engine/simulation.h
                    MISSING common/engine/simulation.h)
corca_include_probe(linked_header_only LINKS corca_random INCLUDES common/random/splitmix64.h)
# corca_map uses common/random in its sources only: PRIVATE, so not passed on.
corca_include_probe(private_header_only LINKS corca_map INCLUDES common/random/splitmix64.h
                    MISSING common/random/splitmix64.h)
# The process flags compile without Fast DDS, and do not reach the adapter's headers.
corca_include_probe(
  flags_without_fast_dds
  LINKS corca_dds_flags
  INCLUDES dds/bus_flags.h
  LINES "#ifdef _FASTDDS_DOMAIN_PARTICIPANT_HPP_" "#error dds/bus_flags.h pulls in Fast DDS"
        "#endif")
corca_include_probe(flags_not_adapter LINKS corca_dds_flags INCLUDES dds/participant.h
                    MISSING dds/participant.h)
