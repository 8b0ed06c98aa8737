# shoal-fault-agent: faulty and hostile agents for the fault tests.
if(NOT SHOAL_BUILD_DDS)
  return()
endif()
add_library(shoal_fault_plan STATIC fault_plan.cpp)
target_include_directories(shoal_fault_plan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_fault_plan PUBLIC shoal::agent_wire_convert shoal::agent shoal::contract
                      shoal::contract_wire shoal::dds_runtime)
shoal_warnings(shoal_fault_plan)

add_executable(shoal-fault-agent main.cpp fault_node.cpp)
target_link_libraries(shoal-fault-agent PRIVATE shoal_fault_plan)
shoal_warnings(shoal-fault-agent)
