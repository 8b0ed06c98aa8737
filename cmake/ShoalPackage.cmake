# Debian packages of the install components (cmake/ShoalInstall.cmake), made by
# `cpack -G DEB` in the build tree:
#   shoal      the runtime component: programs, share/shoal (no source tree needed)
#   shoal-dev  the dev component: static libraries, headers, the CMake package
# Installed under /usr. The runtime's library dependencies come from
# dpkg-shlibdeps; shoal-dev names the -dev packages its CMake package finds.
set(CPACK_PACKAGE_NAME shoal)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VENDOR "shoal")
set(CPACK_PACKAGE_CONTACT "shoal maintainers <shoal@localhost>")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_GENERATOR DEB)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # NAME_VERSION-RELEASE_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME shoal)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# The deploy scripts: bash, flock (util-linux) and, above 48 agents or with a
# discovery server, fast-discovery-server.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "bash, util-linux, procps")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "fastdds-tools, openssl")  # discovery server; make-credentials.sh
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "librsvg2-bin")  # shoal-plot --png
string(CONCAT CPACK_DEBIAN_RUNTIME_DESCRIPTION
       "Fish-inspired collective escape of swarm robots (Li & Yang), over DDS\n"
       "One process per robot, a world and an observer over Fast DDS; the in-process\n"
       "simulator, studies and pictures; scenarios, parameters and QoS profiles.")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME shoal-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "libeigen3-dev (>= 3.4), libyaml-cpp-dev, libfmt-dev, libssl-dev, nlohmann-json3-dev, libcli11-dev")
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
string(CONCAT CPACK_DEBIAN_DEV_DESCRIPTION
       "shoal's algorithm, world and observer libraries (static) and CMake package\n"
       "find_package(shoal) gives shoal::agent, shoal::world, shoal::observer and\n"
       "shoal::contract.")
# cpack packages what the build made; it does not build "all" first (which
# would also relink every test program): build, then package.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
include(CPack)
