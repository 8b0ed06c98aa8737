# deploy/bench.sh: the quick mode runs and its table, JSON and SVG are well-formed.
# Speed targets belong to the benchmark's own table, not to this test.
if(TARGET shoal-dds-harness AND TARGET shoal-bench-binn AND TARGET shoal-bench-controller AND TARGET shoal-bench-sizes
   AND TARGET shoal-study)
  shoal_shell_test(bench_quick bench/quick.sh LABELS bench TIMEOUT 180)
endif()
# --profile: CPU ms per step by role from `perf record -a` (needs perf and root).
if(TARGET shoal-dds-harness AND TARGET shoal-bench-sizes)
  shoal_shell_test(bench_profile bench/profile.sh LABELS bench TIMEOUT 180)
endif()
