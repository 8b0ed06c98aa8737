# shoal-dds-harness: a bare Fast DDS lock-step harness for deploy/bench.sh. One world,
# one optional observer and one process per agent, per-agent topics, the
# message sizes and QoS profiles of shoal, and no shoal code: it links only
# Fast DDS (and, for --version, the header-only command-line conventions and
# the version string), so deploy/bench.sh can show what the middleware alone costs.
if(NOT SHOAL_BUILD_DDS)
  return()
endif()
find_program(SHOAL_HARNESS_FASTDDSGEN fastddsgen REQUIRED)

set(harness_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(harness_gen ${harness_gen_dir}/harness.cxx ${harness_gen_dir}/harnessPubSubTypes.cxx
                ${harness_gen_dir}/harness.h ${harness_gen_dir}/harnessPubSubTypes.h)
add_custom_command(
  OUTPUT ${harness_gen}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${harness_gen_dir}
  COMMAND ${SHOAL_HARNESS_FASTDDSGEN} -cs -replace -d ${harness_gen_dir} ${CMAKE_CURRENT_SOURCE_DIR}/harness.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness.idl ${SHOAL_HARNESS_FASTDDSGEN}
  COMMENT "fastddsgen: generating the harness sample type"
  VERBATIM)
add_library(shoal_harness_wire STATIC ${harness_gen})
target_include_directories(shoal_harness_wire SYSTEM PUBLIC ${harness_gen_dir})
target_link_libraries(shoal_harness_wire PUBLIC fastrtps fastcdr)

add_executable(shoal-dds-harness
  main.cpp
  harness_participant.cpp
  harness_world.cpp
  harness_agent.cpp
  harness_observer.cpp)
target_link_libraries(shoal-dds-harness PRIVATE shoal_harness_wire shoal::cli_support CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json
                      Threads::Threads)
target_compile_features(shoal-dds-harness PRIVATE cxx_std_20)
shoal_warnings(shoal-dds-harness)
