# The Debian package (issue 23, item 1): `cmake --build build --target package` writes
# corca_<version>_amd64.deb with everything cmake/CorcaInstall.cmake installs, under /usr. Its
# shared-library dependencies come from dpkg-shlibdeps; CPACK_DEBIAN_PACKAGE_DEPENDS adds what
# that cannot see: the report's Python and matplotlib, and the tools the maintainer script uses to
# make the service user.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME corca)
set(CPACK_PACKAGE_VENDOR corca)
set(CPACK_PACKAGE_CONTACT "corca maintainers <corca@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "C-ORCA* multi-robot navigation over Fast DDS")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
       "The corca command line (run, launch, plan, render, replay, sweep, report), the DDS "
       "processes corca-agent, corca-simhost and corca-coordinator with their systemd units, "
       "Fast DDS profiles, a few maps, and the libraries with a CMake package for "
       "find_package(corca).")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE amd64)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The package installs its programs; the static libraries, headers and CMake files in it (for
# find_package) also need these to be used, but the programs do not.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-matplotlib, passwd")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "libeigen3-dev, libprotobuf-dev, libcli11-dev, libspdlog-dev, libfastrtps-dev, fastdds-tools")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/deploy/debian/postinst)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
