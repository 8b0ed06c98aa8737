# shoal::world_wire_convert: the world's conversions between wire (IDL) and
# domain types, shared with the wire round-trip tests.
add_library(shoal_world_wire_convert STATIC convert.cpp)
add_library(shoal::world_wire_convert ALIAS shoal_world_wire_convert)
target_include_directories(shoal_world_wire_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shoal_world_wire_convert PUBLIC shoal::contract shoal::contract_wire PRIVATE shoal::dds_runtime)
shoal_warnings(shoal_world_wire_convert)

# shoal-world: the world library wired to DDS (composition root).
add_executable(shoal-world
  main.cpp
  agent_inbox.cpp
  revocation_watch.cpp
  silence_watch.cpp
  world_bus.cpp
  world_loop.cpp
  world_report.cpp)
target_link_libraries(shoal-world PRIVATE shoal::world_wire_convert shoal::world shoal::contract shoal::contract_wire
                      shoal::dds_runtime nlohmann_json::nlohmann_json OpenSSL::Crypto)
shoal_warnings(shoal-world)
