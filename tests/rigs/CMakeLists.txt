# Test rigs: programs that exist for the tests and the benchmark, not for the
# user: the fault agent, the fuzz targets, the endpoint audit, the bare DDS
# harness (deploy/bench.sh compares shoal against it), the secure probe and
# the DynamicTypes reader (types from discovery only).
# Built with the product (the benchmark needs the harness), not only with the
# tests.
set(SHOAL_RIGS fault_agent fuzz audit dds_harness secure_probe dynamic_reader
    CACHE STRING "Test rig folders to build (those that exist)")
foreach(rig ${SHOAL_RIGS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${rig}/CMakeLists.txt)
    add_subdirectory(${rig})
  endif()
endforeach()
