# Unit tests (GoogleTest), one executable per library.
#   shoal_agent_tests      shoal::agent   (BINN, modes, hierarchy, forces, ratio, params)
#   shoal_world_tests      shoal::world   (scenarios, placement, kinematics, sensing)
#   shoal_observer_tests   shoal::observer (metrics, run directory)
#   shoal_sim_runner_tests shoal::sim_runner (determinism of the in-process runner)
#   shoal_dds_tests        shoal::dds_runtime and the processes' wire conversions
# Tests that read files of the source tree get its path as SHOAL_SOURCE_DIR.

function(shoal_unit_test target)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${target} ${T_SOURCES})
  target_link_libraries(${target} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE SHOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  shoal_warnings(${target})
  set(labels unit ${T_LABELS})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}")
endfunction()

shoal_unit_test(shoal_agent_tests
  SOURCES
    agent/shunting_grid_test.cpp
    agent/lyapunov_test.cpp
    agent/neural_map_test.cpp
    agent/command_neuron_test.cpp
    agent/mode_machine_test.cpp
    agent/hierarchy_test.cpp
    agent/adaptive_ratio_test.cpp
    agent/threat_memory_test.cpp
    agent/binn_controller_test.cpp
    agent/params_io_test.cpp
    agent/param_overrides_test.cpp
    agent/param_registry_test.cpp
    agent/world_agreement_test.cpp
    agent/shoal_rules_test.cpp
    agent/unchanged_work_test.cpp
  LIBS shoal::agent OpenSSL::Crypto)

shoal_unit_test(shoal_world_tests
  SOURCES
    world/scenario_loader_test.cpp
    world/random_placement_test.cpp
    world/spatial_grid_test.cpp
    world/world_commands_test.cpp
    world/world_kinematics_test.cpp
    world/sensing_property_test.cpp
    world/shape_test.cpp
    world/world_obstacles_test.cpp
  LIBS shoal::world)

shoal_unit_test(shoal_observer_tests
  SOURCES
    observer/markup_escape_test.cpp
    observer/metrics_test.cpp
    observer/summary_text_test.cpp
    observer/run_writer_test.cpp
    observer/shoal_msgs_test.cpp
    observer/mcap_writer_test.cpp
  LIBS shoal::observer nlohmann_json::nlohmann_json)

shoal_unit_test(shoal_sim_runner_tests
  SOURCES
    observer/sim_determinism_test.cpp
  LIBS shoal::sim_runner shoal::world)

# The DDS runtime: wire round trips through the generated CDR support, the
# --secure properties; and, beside the code they test, the world's mailbox and
# the audit rig's rules.
if(SHOAL_BUILD_DDS)
  shoal_unit_test(shoal_dds_tests
    SOURCES
      dds/wire_roundtrip_test.cpp
      dds/security_test.cpp
      dds/agent_session_test.cpp
      dds/announced_name_test.cpp
      dds/exit_without_teardown_test.cpp
      dds/stall_backoff_test.cpp
      dds/shoal_msgs_cdr_test.cpp
      dds/ros2_names_test.cpp
      dds/type_objects_test.cpp
      ${PROJECT_SOURCE_DIR}/world/app/agent_inbox.cpp
      ${PROJECT_SOURCE_DIR}/world/app/agent_inbox_test.cpp
      ${PROJECT_SOURCE_DIR}/world/app/silence_watch.cpp
      ${PROJECT_SOURCE_DIR}/world/app/silence_watch_test.cpp
      ${PROJECT_SOURCE_DIR}/world/app/revocation_watch.cpp
      ${PROJECT_SOURCE_DIR}/world/app/revocation_watch_test.cpp
      ${PROJECT_SOURCE_DIR}/observer/app/debug_frame_check_test.cpp
      ${PROJECT_SOURCE_DIR}/observer/app/debug_frame_tally.cpp
      ${PROJECT_SOURCE_DIR}/observer/app/debug_frame_tally_test.cpp
      ${PROJECT_SOURCE_DIR}/observer/app/record_continuity.cpp
      ${PROJECT_SOURCE_DIR}/observer/app/record_continuity_test.cpp
      ${PROJECT_SOURCE_DIR}/tests/rigs/audit/audit_rules_test.cpp
    LIBS shoal::dds_runtime shoal::contract_wire shoal::agent_wire_convert shoal::world_wire_convert
         shoal::observer_wire_convert shoal_audit_rules nlohmann_json::nlohmann_json OpenSSL::Crypto
    LABELS dds)
endif()

# Tests owned by others that need sources the lead adds to the libraries
# later: each joins its executable once its file exists AND the library
# lists the source it tests (so a half-landed feature never breaks the build).
function(shoal_add_test_when_library_has test_target test_file library source)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${test_file})
    return()
  endif()
  get_target_property(library_sources ${library} SOURCES)
  if(NOT "${source}" IN_LIST library_sources)
    message(STATUS "unit tests: ${test_file} waits for ${library} to list ${source}")
    return()
  endif()
  target_sources(${test_target} PRIVATE ${test_file})
endfunction()

shoal_add_test_when_library_has(shoal_agent_tests agent/novak_controller_test.cpp shoal_agent src/novak_controller.cpp)
shoal_add_test_when_library_has(shoal_agent_tests agent/berlinger_controller_test.cpp shoal_agent src/berlinger_controller.cpp)
shoal_add_test_when_library_has(shoal_observer_tests observer/trajectory_svg_test.cpp shoal_observer src/trajectory_svg.cpp)
shoal_add_test_when_library_has(shoal_observer_tests observer/replay_html_test.cpp shoal_observer src/replay_html.cpp)
shoal_add_test_when_library_has(shoal_observer_tests observer/run_reader_test.cpp shoal_observer src/run_reader.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/study/study_tests.cmake OPTIONAL)  # study helper: tests of tools/study

# The swarm manifest's checks (tools/manifest).
if(TARGET shoal_swarm_manifest)
  shoal_unit_test(shoal_manifest_tests
    SOURCES manifest/swarm_manifest_test.cpp
    LIBS shoal_swarm_manifest)
endif()
