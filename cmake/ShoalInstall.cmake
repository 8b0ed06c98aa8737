# Installing shoal (`cmake --install build --prefix P`, and the .deb packages of
# cmake/ShoalPackage.cmake) as two components:
#   runtime  the programs (bin/), QoS profiles, scenarios, parameters and the
#            deploy scripts (share/shoal/): enough for a run, no source tree
#   dev      the libraries, their headers (include/shoal/) and the exported
#            CMake package: find_package(shoal) gives shoal::agent,
#            shoal::world, shoal::observer and shoal::contract
# Included last from the top-level CMakeLists.txt, so the libraries' own
# CMakeLists stay about building; this file only says what is installed.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SHOAL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/shoal CACHE STRING
    "Where shoalConfig.cmake is installed, relative to the prefix")

# A library of the exported package: its name there (shoal::NAME), and its
# include directories split into the build tree's and the installed one.
function(shoal_exported_library target name)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(split "")
  foreach(dir IN LISTS dirs)
    if(dir MATCHES "^\\$<")  # already a generator expression
      list(APPEND split "${dir}")
    elseif(dir)
      list(APPEND split "$<BUILD_INTERFACE:${dir}>")
    endif()
  endforeach()
  list(APPEND split "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${split}" EXPORT_NAME ${name})
endfunction()

# The algorithm, the world and the observer, and what they link: the contract,
# the command-line conventions and version (the world's scenario loader reads
# input text through them), and the observer's embedded replay template.
set(shoal_exported contract:shoal_contract version:shoal_version cli_support:shoal_cli_support
    agent:shoal_agent world:shoal_world observer_assets:shoal_observer_assets observer:shoal_observer)
set(shoal_exported_targets "")
foreach(pair IN LISTS shoal_exported)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 target)
  shoal_exported_library(${target} ${name})
  list(APPEND shoal_exported_targets ${target})
endforeach()

install(TARGETS ${shoal_exported_targets}
        EXPORT shoalTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY
          ${PROJECT_SOURCE_DIR}/idl/include/
          ${PROJECT_SOURCE_DIR}/idl/cli/include/
          ${PROJECT_SOURCE_DIR}/agent/include/
          ${PROJECT_SOURCE_DIR}/world/include/
          ${PROJECT_SOURCE_DIR}/observer/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT dev
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT shoalTargets
        NAMESPACE shoal::
        DESTINATION ${SHOAL_INSTALL_CMAKEDIR}
        COMPONENT dev)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/shoalConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/shoalConfig.cmake
                              INSTALL_DESTINATION ${SHOAL_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/shoalConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)  # 0.x: a minor release may break the API
install(FILES ${PROJECT_BINARY_DIR}/cmake/shoalConfig.cmake ${PROJECT_BINARY_DIR}/cmake/shoalConfigVersion.cmake
        DESTINATION ${SHOAL_INSTALL_CMAKEDIR}
        COMPONENT dev)

# The programs a user runs (the test rigs and benchmarks stay in the build tree).
foreach(program shoal-sim shoal-study shoal-plot shoal-binn shoal-agent shoal-world shoal-observer shoal-manifest)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
  endif()
endforeach()

# share/shoal: the programs look for qos/shoal.xml at <bin>/../share/shoal, and
# the deploy scripts keep the layout of deploy/ (they find bin/ from there).
set(shoal_share ${CMAKE_INSTALL_DATADIR}/shoal)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/qos ${PROJECT_SOURCE_DIR}/deploy/scenarios
                  ${PROJECT_SOURCE_DIR}/deploy/params
        DESTINATION ${shoal_share} COMPONENT runtime)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/launch-local.sh DESTINATION ${shoal_share}/deploy COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/lib/processes.sh ${PROJECT_SOURCE_DIR}/deploy/lib/crash_capture.sh
        DESTINATION ${shoal_share}/deploy/lib COMPONENT runtime)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/hosts/launch-host.sh ${PROJECT_SOURCE_DIR}/deploy/hosts/make-profile.sh
        DESTINATION ${shoal_share}/deploy/hosts COMPONENT runtime)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/security/make-credentials.sh
                 ${PROJECT_SOURCE_DIR}/deploy/security/bundle-for-host.sh
        DESTINATION ${shoal_share}/deploy/security COMPONENT runtime)

# The licence, how to cite shoal and the paper it implements, and the install
# guide (the systemd units' Documentation=).
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CITATION.cff ${PROJECT_SOURCE_DIR}/docs/install.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# systemd: the units (their ExecStart names the programs under the prefix the
# install runs with, which cpack sets to /usr), the system user, the
# environment file's template and the script that fills it from a manifest.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/systemd/install-units.sh DESTINATION ${shoal_share}/deploy/systemd
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/systemd/shoal.env DESTINATION ${shoal_share}/deploy/systemd COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/systemd/shoal.sysusers DESTINATION lib/sysusers.d RENAME shoal.conf
        COMPONENT runtime)
install(CODE "
  foreach(unit shoal-agent@.service shoal-world.service shoal-observer.service)
    set(SHOAL_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
    set(to \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/\${unit}\")
    message(STATUS \"Installing: \${to}\")
    configure_file(\"${PROJECT_SOURCE_DIR}/deploy/systemd/\${unit}\" \"\${to}\" @ONLY)
  endforeach()" COMPONENT runtime)
