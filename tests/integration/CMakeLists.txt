# Integration tests are shell scripts run by CTest. Each area keeps its own list.
# shoal_shell_test(name script [LABELS ...] [TIMEOUT s])
function(shoal_shell_test name script)
  cmake_parse_arguments(T "" "TIMEOUT" "LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_test(NAME ${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES
    TIMEOUT ${T_TIMEOUT}
    LABELS "integration;${T_LABELS}"
    ENVIRONMENT "SHOAL_BIN=${PROJECT_BINARY_DIR}/bin;SHOAL_SOURCE=${PROJECT_SOURCE_DIR};SHOAL_BUILD=${PROJECT_BINARY_DIR}")
endfunction()

foreach(area core dds security hosts faults viz study bench install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
  endif()
endforeach()
