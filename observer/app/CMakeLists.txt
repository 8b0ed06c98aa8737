# shoal::observer_wire_convert: the observer's conversions between wire (IDL)
# and domain types, shared with the wire round-trip tests.
add_library(shoal_observer_wire_convert STATIC convert.cpp)
add_library(shoal::observer_wire_convert ALIAS shoal_observer_wire_convert)
target_include_directories(shoal_observer_wire_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shoal_observer_wire_convert PUBLIC shoal::observer shoal::contract shoal::contract_wire
                      PRIVATE shoal::dds_runtime)
shoal_warnings(shoal_observer_wire_convert)

# shoal-observer: the observer library wired to DDS (composition root).
add_executable(shoal-observer
  main.cpp
  debug_frame_tally.cpp
  observer_node.cpp
  record_continuity.cpp)
target_link_libraries(shoal-observer PRIVATE shoal::observer_wire_convert shoal::observer shoal::contract
                      shoal::contract_wire shoal::dds_runtime nlohmann_json::nlohmann_json)
shoal_warnings(shoal-observer)
