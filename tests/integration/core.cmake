# Integration tests of the in-process runner shoal-sim: --help,
# bad inputs exit 2 with file:line messages, --set overrides, byte-identical reruns, and each
# of the paper's three scenarios ending with success. No processes are left
# behind: shoal-sim runs in the foreground of each script.
shoal_shell_test(core_sim_help core/sim_help.sh LABELS core TIMEOUT 30)
shoal_shell_test(core_sim_bad_inputs core/sim_bad_inputs.sh LABELS core TIMEOUT 60)
shoal_shell_test(core_sim_set core/sim_set.sh LABELS core TIMEOUT 120)
shoal_shell_test(core_sim_determinism core/sim_determinism.sh LABELS core TIMEOUT 300)
shoal_shell_test(core_scenario_static core/scenario_static.sh LABELS core TIMEOUT 300)
shoal_shell_test(core_scenario_moving core/scenario_moving.sh LABELS core TIMEOUT 300)
shoal_shell_test(core_scenario_new_threats core/scenario_new_threats.sh LABELS core TIMEOUT 300)
