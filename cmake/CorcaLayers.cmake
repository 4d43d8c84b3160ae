# The layers of corca, as the build enforces them (docs/architecture.md, "Layers").
#
# A layer is a target plus the folders (or files) of the source tree that are its own. No target
# has the source root as an include directory: each layer gets an include root of its own in the
# build tree, ${CMAKE_BINARY_DIR}/include/<layer>, holding symbolic links to its folders under
# their usual names (include/map/common/map -> common/map). A file can therefore include
# "common/map/grid.h" only if its target links corca_map, directly or through a PUBLIC
# dependency; including a module it does not link, header-only or not, fails to compile.
#
# Layers are declared bottom up, and a layer may link only layers declared before it, so the
# order of declaration is the order of the floors and no arrow can point up. corca_write_layers()
# checks that after every target is known and writes the graph to ${CMAKE_BINARY_DIR}/layers.json,
# which tools/check_layers.py reads to check every #include of the tree against it.

set(CORCA_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)

# corca_layer(<name> TARGET <target> [SOURCES <path>...] [GENERATED <include prefix>...])
#   SOURCES: folders or files of the source tree (relative to its root) that belong to the layer;
#     they are linked into its include root.
#   GENERATED: include prefixes of headers the target generates and puts on its own include path
#     (the layer check maps includes that start with them to this layer).
function(corca_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "TARGET" "SOURCES;GENERATED")
  if(NOT ARG_TARGET)
    message(FATAL_ERROR "corca_layer(${name}): TARGET is required")
  endif()
  get_property(layers GLOBAL PROPERTY CORCA_LAYERS)
  if(name IN_LIST layers)
    message(FATAL_ERROR "corca_layer(${name}): declared twice")
  endif()

  get_target_property(type ${ARG_TARGET} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  elseif(type STREQUAL "EXECUTABLE")
    set(scope PRIVATE)
  else()
    set(scope PUBLIC)
  endif()

  if(ARG_SOURCES)
    set(root ${CORCA_INCLUDE_ROOT}/${name})
    foreach(path IN LISTS ARG_SOURCES)
      if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${path})
        message(FATAL_ERROR "corca_layer(${name}): ${path} does not exist")
      endif()
      get_filename_component(parent ${root}/${path} DIRECTORY)
      file(MAKE_DIRECTORY ${parent})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${path} ${root}/${path} SYMBOLIC)
    endforeach()
    target_include_directories(${ARG_TARGET} ${scope} ${root})
  endif()

  set_property(GLOBAL APPEND PROPERTY CORCA_LAYERS ${name})
  set_property(GLOBAL PROPERTY CORCA_LAYER_${name}_TARGET ${ARG_TARGET})
  set_property(GLOBAL PROPERTY CORCA_LAYER_${name}_SOURCES "${ARG_SOURCES}")
  set_property(GLOBAL PROPERTY CORCA_LAYER_${name}_GENERATED "${ARG_GENERATED}")
  set_property(GLOBAL PROPERTY CORCA_LAYER_OF_${ARG_TARGET} ${name})
endfunction()

# With CORCA_CORE_PCH, the modules of common/ share one precompiled header of the standard
# headers they include most, built by the first module with sources: parsing those headers is
# most of each core file's compile time, and CI (scripts/test.sh) compiles the core twice. It
# only adds headers ahead of each file, so a file that lacks one of its includes compiles there
# but still fails in every build without it.
function(corca_core_pch target)
  if(NOT CORCA_CORE_PCH)
    return()
  endif()
  get_property(first GLOBAL PROPERTY CORCA_CORE_PCH_TARGET)
  if(first)
    target_precompile_headers(${target} REUSE_FROM ${first})
  else()
    target_precompile_headers(
      ${target} PRIVATE <algorithm> <array> <cmath> <cstddef> <cstdint> <deque> <limits> <map>
      <optional> <set> <span> <sstream> <stdexcept> <string> <unordered_map> <utility> <vector>)
    set_property(GLOBAL PROPERTY CORCA_CORE_PCH_TARGET ${target})
  endif()
endfunction()

# corca_module(<name> [PUBLIC <dep>...] [PRIVATE <dep>...])
#   One module of common/: the library corca_<name> from common/<name>/*.cpp, or an INTERFACE
#   library when the folder has headers only. A dependency is another module's name or an
#   imported target (Eigen3::Eigen); PUBLIC for what the module's headers include, PRIVATE for
#   what only its sources do.
function(corca_module name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "PUBLIC;PRIVATE")
  set(target corca_${name})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/common/${name}/*.cpp)
  if(sources)
    add_library(${target} STATIC ${sources})
    target_compile_options(${target} PRIVATE ${CORCA_CORE_FLAGS})
    corca_core_pch(${target})
    set(public PUBLIC)
  else()
    if(ARG_PRIVATE)
      message(FATAL_ERROR "corca_module(${name}): a header-only module has no PRIVATE dependencies")
    endif()
    add_library(${target} INTERFACE)
    set(public INTERFACE)
  endif()
  corca_layer(${name} TARGET ${target} SOURCES common/${name})
  # Eigen's vectorised paths must not change the arithmetic between builds: every module and
  # everything that links one compiles with these.
  target_compile_definitions(${target} ${public} EIGEN_DONT_VECTORIZE EIGEN_DONT_ALIGN_STATICALLY)
  foreach(kind PUBLIC PRIVATE)
    if(kind STREQUAL "PUBLIC")
      set(scope ${public})
    else()
      set(scope PRIVATE)
    endif()
    foreach(dep IN LISTS ARG_${kind})
      if(TARGET corca_${dep})
        target_link_libraries(${target} ${scope} corca_${dep})
      elseif(dep MATCHES "::")
        target_link_libraries(${target} ${scope} ${dep})
      else()
        message(FATAL_ERROR "corca_module(${name}): ${dep} is not a module declared before it")
      endif()
    endforeach()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY CORCA_MODULES ${name})
endfunction()

# The layers a target links (PUBLIC, PRIVATE or INTERFACE), by layer name.
function(corca_layer_deps target out)
  set(deps)
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libs ${target} ${property})
    if(NOT libs)
      continue()
    endif()
    foreach(lib IN LISTS libs)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
      get_property(layer GLOBAL PROPERTY CORCA_LAYER_OF_${lib})
      if(layer AND NOT layer IN_LIST deps)
        list(APPEND deps ${layer})
      endif()
    endforeach()
  endforeach()
  set(${out} ${deps} PARENT_SCOPE)
endfunction()

# Checks that every layer links only layers declared before it and writes layers.json.
function(corca_write_layers)
  get_property(layers GLOBAL PROPERTY CORCA_LAYERS)
  set(json "{\"layers\": []}")
  set(index 0)
  set(below)
  foreach(name IN LISTS layers)
    get_property(target GLOBAL PROPERTY CORCA_LAYER_${name}_TARGET)
    corca_layer_deps(${target} deps)
    foreach(dep IN LISTS deps)
      if(NOT dep IN_LIST below)
        message(FATAL_ERROR "Layer ${name} (${target}) links layer ${dep}, which is not below it: "
                            "layers are declared bottom up (cmake/CorcaLayers.cmake)")
      endif()
    endforeach()
    string(JSON json SET "${json}" layers ${index} "{}")
    string(JSON json SET "${json}" layers ${index} name "\"${name}\"")
    string(JSON json SET "${json}" layers ${index} target "\"${target}\"")
    foreach(field sources generated deps)
      if(field STREQUAL "deps")
        set(values ${deps})
      else()
        string(TOUPPER ${field} upper)
        get_property(values GLOBAL PROPERTY CORCA_LAYER_${name}_${upper})
      endif()
      set(array "[]")
      set(i 0)
      foreach(value IN LISTS values)
        string(JSON array SET "${array}" ${i} "\"${value}\"")
        math(EXPR i "${i} + 1")
      endforeach()
      string(JSON json SET "${json}" layers ${index} ${field} "${array}")
    endforeach()
    list(APPEND below ${name})
    math(EXPR index "${index} + 1")
  endforeach()
  # Rewritten only when it changes.
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/layers.json CONTENT "${json}\n" @ONLY)
endfunction()
