# What `cmake --install` puts where (issue 23, item 1): the programs, the report script, the
# deploy profiles and systemd units, the docs, a few maps, and the libraries with their headers
# and a CMake package, so that another project can `find_package(corca)` and link
# `corca::<layer>` (docs/deploy.md).
#
# The libraries are exported in three sets, each a component of the package, so that a project
# that only wants the pure core does not need Protobuf or Fast DDS installed:
#   core  every module of common/ (corca::geometry ... corca::robot) and corca::core: Eigen
#   io    corca::process, corca::proto, corca::io, corca::flags: Protobuf, CLI11
#   dds   corca::idl, corca::ros_idl, corca::dds_flags, corca::dds: Fast DDS, spdlog
# A target is named by its layer (cmake/CorcaLayers.cmake), and its headers keep the paths the
# tree includes them by ("common/map/grid.h", "io/proto/plan.pb.h", "idl/corca_messages.h"),
# under one include root, include/corca, so nothing lands in the system's own include folders.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CORCA_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/corca)
set(CORCA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/corca)
set(CORCA_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/corca)

# corca_install_layers(<component> <layer>...): installs each layer's library (exported as
# corca::<layer>) and the headers of its source folders or files.
function(corca_install_layers component)
  foreach(layer IN LISTS ARGN)
    get_property(target GLOBAL PROPERTY CORCA_LAYER_${layer}_TARGET)
    if(NOT target)
      message(FATAL_ERROR "corca_install_layers: no layer ${layer}")
    endif()
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer})
    # The include roots of the build (its symbolic links, the generated folders) are paths of the
    # build tree: installed, the target's include path is include/corca (INCLUDES below).
    get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
    if(dirs)
      list(TRANSFORM dirs REPLACE "^([^$].*)$" "$<BUILD_INTERFACE:\\1>")
      set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${dirs}")
    endif()
    install(
      TARGETS ${target}
      EXPORT corca-${component}
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
      INCLUDES
      DESTINATION ${CORCA_INSTALL_INCLUDEDIR})
    get_property(sources GLOBAL PROPERTY CORCA_LAYER_${layer}_SOURCES)
    foreach(path IN LISTS sources)
      get_filename_component(parent ${path} DIRECTORY)
      if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${path})
        install(
          DIRECTORY ${PROJECT_SOURCE_DIR}/${path}
          DESTINATION ${CORCA_INSTALL_INCLUDEDIR}/${parent}
          COMPONENT dev
          FILES_MATCHING
          PATTERN "*.h")
      elseif(path MATCHES "\\.h$")
        install(FILES ${PROJECT_SOURCE_DIR}/${path} DESTINATION ${CORCA_INSTALL_INCLUDEDIR}/${parent}
                COMPONENT dev)
      endif()
    endforeach()
  endforeach()
  install(
    EXPORT corca-${component}
    NAMESPACE corca::
    FILE corca-${component}-targets.cmake
    DESTINATION ${CORCA_INSTALL_CMAKEDIR}
    COMPONENT dev)
endfunction()

get_property(CORCA_MODULES GLOBAL PROPERTY CORCA_MODULES)
corca_install_layers(core ${CORCA_MODULES} core)
corca_install_layers(io process proto io flags)
corca_install_layers(dds idl ros_idl dds_flags dds)

# The generated headers, under the paths the tree includes them by. The Protobuf headers include
# each other as "proto/<name>.pb.h": corca::proto's installed include path also has io/.
target_include_directories(corca_proto INTERFACE $<INSTALL_INTERFACE:${CORCA_INSTALL_INCLUDEDIR}/io>)
install(
  DIRECTORY ${CMAKE_BINARY_DIR}/io/proto/
  DESTINATION ${CORCA_INSTALL_INCLUDEDIR}/io/proto
  COMPONENT dev
  FILES_MATCHING
  PATTERN "*.pb.h")
install(
  DIRECTORY ${CMAKE_BINARY_DIR}/idl/generated/idl/
  DESTINATION ${CORCA_INSTALL_INCLUDEDIR}/idl
  COMPONENT dev
  FILES_MATCHING
  PATTERN "*.h")
install(
  DIRECTORY ${CMAKE_BINARY_DIR}/idl/ros_generated/idl/ros2/
  DESTINATION ${CORCA_INSTALL_INCLUDEDIR}/idl/ros2
  COMPONENT dev
  FILES_MATCHING
  PATTERN "*.h")

configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/corca-config.cmake.in ${CMAKE_BINARY_DIR}/corca-config.cmake
  INSTALL_DESTINATION ${CORCA_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/corca-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/corca-config.cmake ${CMAKE_BINARY_DIR}/corca-config-version.cmake
        DESTINATION ${CORCA_INSTALL_CMAKEDIR} COMPONENT dev)

# The report's helpers beside report.py (tools/CMakeLists.txt installs report.py itself, where
# `corca report` looks for it).
install(FILES ${PROJECT_SOURCE_DIR}/tools/report/summarize.py
              ${PROJECT_SOURCE_DIR}/tools/report/mapf_tables.py DESTINATION ${CORCA_INSTALL_DATADIR})

# Deployment: the Fast DDS profiles, example confs, systemd units, the system user and the state
# directory of the setup cache (docs/deploy.md).
install(FILES ${PROJECT_SOURCE_DIR}/deploy/fastdds-network.xml
              ${PROJECT_SOURCE_DIR}/deploy/fastdds-discovery-server.xml
        DESTINATION ${CORCA_INSTALL_DATADIR}/deploy)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/conf/ DESTINATION ${CORCA_INSTALL_DATADIR}/conf)
# Units, sysusers.d and tmpfiles.d belong under /usr/lib whatever the prefix's lib folder is
# called (lib/x86_64-linux-gnu for libraries on Debian).
install(FILES ${PROJECT_SOURCE_DIR}/deploy/systemd/corca-agent@.service
              ${PROJECT_SOURCE_DIR}/deploy/systemd/corca-simhost.service
              ${PROJECT_SOURCE_DIR}/deploy/systemd/corca-coordinator.service
        DESTINATION lib/systemd/system)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/systemd/sysusers.conf DESTINATION lib/sysusers.d
        RENAME corca.conf)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/systemd/tmpfiles.conf DESTINATION lib/tmpfiles.d
        RENAME corca.conf)

# A few maps and scenarios, so that an installed corca runs something at once.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/maps DESTINATION ${CORCA_INSTALL_DATADIR}/data)
install(FILES ${PROJECT_SOURCE_DIR}/data/SOURCES.md DESTINATION ${CORCA_INSTALL_DATADIR}/data)
install(FILES ${PROJECT_SOURCE_DIR}/data/scens/random-64-64-10-random-1.scen
              ${PROJECT_SOURCE_DIR}/data/scens/room-32-32-4-random-1.scen
              ${PROJECT_SOURCE_DIR}/data/scens/warehouse-20-40-10-2-1-random-1.scen
        DESTINATION ${CORCA_INSTALL_DATADIR}/data/scens)
install(FILES ${PROJECT_SOURCE_DIR}/data/scens/gap/gap-64-64-1.scen
        DESTINATION ${CORCA_INSTALL_DATADIR}/data/scens/gap)

install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        PATTERN "results" EXCLUDE PATTERN "report" EXCLUDE)
