# Fault tests: crashed and restarted processes, lost packets, faulty
# agents, malformed files and command lines. Each reserves its own DDS domain
# (lib.sh) so they may run in parallel; each stops what it started.
shoal_shell_test(faults_bad_files faults/bad_files.sh LABELS faults TIMEOUT 300)
shoal_shell_test(faults_cli faults/cli.sh LABELS faults TIMEOUT 300)
shoal_shell_test(faults_fuzz_replay faults/fuzz_replay.sh LABELS "faults;fuzz" TIMEOUT 300)
shoal_shell_test(faults_fuzz_libfuzzer faults/fuzz_libfuzzer.sh LABELS "faults;fuzz" TIMEOUT 1500)
set_tests_properties(faults_fuzz_libfuzzer PROPERTIES SKIP_RETURN_CODE 77)

if(NOT SHOAL_BUILD_DDS)
  return()
endif()
foreach(mode lockstep realtime)
  shoal_shell_test(faults_agent_killed_${mode} faults/agent_killed.sh LABELS faults TIMEOUT 300)
  shoal_shell_test(faults_agent_restart_${mode} faults/agent_restart.sh LABELS faults TIMEOUT 300)
  shoal_shell_test(faults_world_killed_${mode} faults/world_killed.sh LABELS faults TIMEOUT 300)
  set_property(TEST faults_agent_killed_${mode} faults_agent_restart_${mode} faults_world_killed_${mode}
               APPEND PROPERTY ENVIRONMENT "FAULTS_MODE=${mode}")
endforeach()
shoal_shell_test(faults_duplicate_id faults/duplicate_id.sh LABELS faults TIMEOUT 300)
shoal_shell_test(faults_observer_restart faults/observer_restart.sh LABELS faults TIMEOUT 300)
shoal_shell_test(faults_signals faults/signals.sh LABELS faults TIMEOUT 600)
shoal_shell_test(faults_packet_loss faults/packet_loss.sh LABELS faults TIMEOUT 900)
shoal_shell_test(faults_late_start faults/late_start.sh LABELS faults TIMEOUT 300)
shoal_shell_test(faults_hostile_commands faults/hostile_commands.sh LABELS faults TIMEOUT 600)
shoal_shell_test(faults_forged_frames faults/forged_frames.sh LABELS faults TIMEOUT 300)

if(TARGET shoal_fault_plan)
  add_executable(shoal_fault_agent_tests ${PROJECT_SOURCE_DIR}/tests/rigs/fault_agent/fault_plan_test.cpp)
  target_link_libraries(shoal_fault_agent_tests PRIVATE shoal_fault_plan GTest::gtest GTest::gtest_main)
  shoal_warnings(shoal_fault_agent_tests)
  gtest_discover_tests(shoal_fault_agent_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;faults")
endif()
