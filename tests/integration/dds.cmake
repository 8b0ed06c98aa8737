# Integration tests of the distributed runtime. Each test reserves
# its own DDS domain id (lib.sh), so they may run in parallel.
if(NOT SHOAL_BUILD_DDS)
  return()
endif()
shoal_shell_test(dds_scenario_static dds/scenario_static.sh LABELS dds TIMEOUT 300)
shoal_shell_test(dds_scenario_moving dds/scenario_moving.sh LABELS dds TIMEOUT 300)
shoal_shell_test(dds_scenario_new_threats dds/scenario_new_threats.sh LABELS dds TIMEOUT 300)
shoal_shell_test(dds_equivalence dds/equivalence.sh LABELS dds TIMEOUT 600)
shoal_shell_test(dds_isolation_audit dds/isolation_audit.sh LABELS dds TIMEOUT 300)
shoal_shell_test(dds_local_sensing dds/local_sensing.sh LABELS dds TIMEOUT 300)
shoal_shell_test(dds_start_timeout dds/start_timeout.sh LABELS dds TIMEOUT 120)
shoal_shell_test(dds_params_disagree dds/params_disagree.sh LABELS dds TIMEOUT 120)
shoal_shell_test(dds_interrupt dds/interrupt.sh LABELS dds TIMEOUT 120)
shoal_shell_test(dds_lost_agent dds/lost_agent.sh LABELS dds TIMEOUT 180)
shoal_shell_test(dds_late_observer dds/late_observer.sh LABELS dds TIMEOUT 180)

shoal_shell_test(dds_cleanup_on_failure dds/cleanup_on_failure.sh LABELS dds TIMEOUT 180)
shoal_shell_test(dds_dynamic_types dds/dynamic_types.sh LABELS dds TIMEOUT 180)
