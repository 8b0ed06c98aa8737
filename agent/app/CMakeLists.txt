# shoal::agent_wire_convert: the agent's conversions between wire (IDL) and
# domain types, shared with the fault agent and the wire round-trip tests.
add_library(shoal_agent_wire_convert STATIC convert.cpp)
add_library(shoal::agent_wire_convert ALIAS shoal_agent_wire_convert)
target_include_directories(shoal_agent_wire_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shoal_agent_wire_convert PUBLIC shoal::agent shoal::contract shoal::contract_wire
                      PRIVATE shoal::dds_runtime)
shoal_warnings(shoal_agent_wire_convert)

# shoal-agent: the agent controller wired to DDS (composition root).
add_executable(shoal-agent
  main.cpp
  agent_node.cpp
  view_recorder.cpp)
target_link_libraries(shoal-agent PRIVATE shoal::agent_wire_convert shoal::agent shoal::contract shoal::contract_wire
                      shoal::dds_runtime)
shoal_warnings(shoal-agent)
