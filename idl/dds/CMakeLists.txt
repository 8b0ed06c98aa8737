# shoal::dds_runtime: the DDS runtime the shoal processes share (participant
# from QoS profiles, transports, the security entry point and the diagnosis
# of a refused secure participant, signals, common options, the wire enums,
# the session of an agent process).
find_package(tinyxml2 REQUIRED)
add_library(shoal_dds_runtime STATIC
  src/agent_session.cpp
  src/announced_name.cpp
  src/common_options.cpp
  src/discovery_log.cpp
  src/exit_without_teardown.cpp
  src/participant.cpp
  src/qos_profiles.cpp
  src/security.cpp
  src/security_diagnosis.cpp
  src/security_files.cpp
  src/stop_signal.cpp
  src/transport.cpp
  src/writer_match.cpp)
add_library(shoal::dds_runtime ALIAS shoal_dds_runtime)
target_include_directories(shoal_dds_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shoal_dds_runtime
  PUBLIC shoal::contract_wire shoal::contract shoal::cli_support CLI11::CLI11 spdlog::spdlog Threads::Threads
  PRIVATE OpenSSL::Crypto tinyxml2::tinyxml2)
target_compile_features(shoal_dds_runtime PUBLIC cxx_std_20)
shoal_warnings(shoal_dds_runtime)
