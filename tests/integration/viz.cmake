# Pictures: trajectory SVG/PNG and the HTML replay (tests/integration/viz/).
# They need shoal-plot and shoal-plot-fixture (tools/plot), which exist once the
# observer library lists the viz sources.
if(TARGET shoal-plot AND TARGET shoal-plot-fixture)
  shoal_shell_test(viz_replay_chromium viz/replay_chromium.sh LABELS viz TIMEOUT 300)
  set_tests_properties(viz_replay_chromium PROPERTIES SKIP_RETURN_CODE 77)
  shoal_shell_test(viz_plot_cli viz/plot_cli.sh LABELS viz TIMEOUT 120)
endif()
if(TARGET shoal-plot AND TARGET shoal-plot-fixture)
  shoal_shell_test(viz_mcap_reference_reader viz/mcap_reference_reader.sh LABELS viz TIMEOUT 300)
  set_tests_properties(viz_mcap_reference_reader PROPERTIES SKIP_RETURN_CODE 77)
endif()
if(TARGET shoal-plot AND TARGET shoal-observer AND TARGET shoal-world AND TARGET shoal-agent)
  shoal_shell_test(viz_mcap_observer viz/mcap_observer.sh LABELS viz dds TIMEOUT 300)
  set_tests_properties(viz_mcap_observer PROPERTIES SKIP_RETURN_CODE 77)
endif()
