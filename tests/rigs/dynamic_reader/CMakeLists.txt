# shoal-dynamic-reader: a subscriber that knows shoal's types only from
# discovery (TypeInformation and the type lookup service). It must not link
# shoal::contract_wire or anything built on it: that is what it proves.
if(NOT SHOAL_BUILD_DDS)
  return()
endif()
add_executable(shoal-dynamic-reader main.cpp type_discovery.cpp type_builder.cpp dynamic_json.cpp)
target_link_libraries(shoal-dynamic-reader PRIVATE fastrtps fastcdr shoal::cli_support nlohmann_json::nlohmann_json)
shoal_warnings(shoal-dynamic-reader)
