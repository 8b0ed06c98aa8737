# shoal-audit: endpoint audit of a live domain (built-in discovery listeners).
if(NOT SHOAL_BUILD_DDS)
  return()
endif()
add_library(shoal_audit_rules STATIC audit_rules.cpp)
target_include_directories(shoal_audit_rules PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_audit_rules PUBLIC shoal::contract fmt::fmt PRIVATE shoal::dds_runtime)
shoal_warnings(shoal_audit_rules)

add_executable(shoal-audit main.cpp discovery_collector.cpp)
target_link_libraries(shoal-audit PRIVATE shoal_audit_rules shoal::dds_runtime shoal::world nlohmann_json::nlohmann_json)
shoal_warnings(shoal-audit)
