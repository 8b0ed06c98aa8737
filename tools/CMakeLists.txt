# The product's programs, composition roots that link several libraries: the
# in-process simulator, the BINN inspector, the studies, the pictures and the
# benchmarks. The test rigs are in tests/rigs.
set(SHOAL_TOOLS sim binn study plot bench
    CACHE STRING "Tool folders to build (those that exist)")
foreach(tool ${SHOAL_TOOLS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()

# shoal-manifest is part of the deploy scripts (launch-host.sh --manifest,
# systemd/install-units.sh), so it is built whatever SHOAL_TOOLS says.
add_subdirectory(manifest)
