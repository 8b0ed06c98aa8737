# shoal-secure-probe: the outsider/attacker participant of the DDS-Security tests. The diagnosis
# of a refused secure participant it prints is the DDS runtime's (shoal/security/).
if(NOT SHOAL_BUILD_DDS)
  return()
endif()

add_executable(shoal-secure-probe
  main.cpp
  probe.cpp
  probe_report.cpp
  raw_payload_type.cpp
  security_properties.cpp)
if(TARGET shoal::contract_wire)
  # Real type names, key kinds and well-formed samples on the shoal topics.
  target_sources(shoal-secure-probe PRIVATE topic_typing_wire.cpp)
  target_link_libraries(shoal-secure-probe PRIVATE shoal::contract_wire)
else()
  target_sources(shoal-secure-probe PRIVATE topic_typing_plain.cpp)
endif()
target_link_libraries(shoal-secure-probe PRIVATE
  shoal::dds_runtime shoal::contract fastrtps fastcdr
  shoal::cli_support spdlog::spdlog nlohmann_json::nlohmann_json)
shoal_warnings(shoal-secure-probe)
