#!/usr/bin/env bash
# Given the built tools, when deploy/bench.sh --quick runs, then it exits 0, prints the table,
# writes bench.json whose rows are all finite numbers (> 0 for every rate, time, size and ratio;
# counts of stale commands may be 0), one table line per row, the figures of every section, an
# SVG plot of both lock-step series, and no process it started is still running.
set -uo pipefail
source "$SHOAL_SOURCE/tests/integration/lib.sh"
source "$SHOAL_SOURCE/tests/integration/bench/bench_lib.sh"
shoal_require_bins shoal-bench-binn shoal-sim shoal-study shoal-world shoal-agent shoal-observer \
  shoal-dds-harness shoal-bench-sizes
tmp=$(mktemp -d)
trap 'rc=$?; shoal_stop_tracked 5; rm -rf "$tmp"; exit $rc' EXIT

run_bench "$tmp/bench" --quick

out=$tmp/bench
for f in bench.json bench.md steps_vs_n.svg pids; do [[ -s $out/$f ]] || shoal_fail "no $f"; done
grep -q '^| section | figure | value | unit | target | met | note |$' "$tmp/bench.stdout" || shoal_fail "no table on stdout"

jq -e '.schema == "shoal.bench/1" and .quick == true and (.rows | length) > 0' "$out/bench.json" > /dev/null \
  || shoal_fail "bench.json is not a shoal.bench/1 quick report with rows"
bad=$(jq -r '.rows[] | select((.value | type) != "number" or (.value | isinfinite) or (.value | isnan)
                              or (.unit != "commands" and .value <= 0) or (.unit == "commands" and .value < 0))
                     | "\(.key)=\(.value)"' "$out/bench.json")
[[ -z $bad ]] || shoal_fail "figures that are not positive numbers: $bad"

rows=$(jq '.rows | length' "$out/bench.json")
lines=$(grep -Ec '^\| [a-z]+ \| [a-z0-9_]+ \| [-0-9.e+]+ \|' "$out/bench.md")
((lines == rows)) || shoal_fail "bench.md has $lines figure lines for $rows rows"

for key in binn_70_updates_per_s binn_70_vs_scalar binn_17_updates_per_s controller_13_ns_per_robot_step \
           controller_13_ns_per_robot_step_float sim_13_grid_robot_steps_per_s \
           sim_13_brute_robot_steps_per_s sim_100_grid_robot_steps_per_s study_2x5_wall_s \
           lockstep_13_shoal_steps_per_s lockstep_13_harness_steps_per_s lockstep_13_shoal_vs_harness \
           lockstep_13_shoal_startup_s lockstep_13_shoal_pss_per_agent_mb lockstep_32_shoal_steps_per_s \
           lockstep_32_harness_steps_per_s realtime_13_stale_commands realtime_max_n; do
  jq -e --arg k "$key" '.figures | has($k)' "$out/bench.json" > /dev/null || shoal_fail "no figure $key"
done
python3 - "$out/steps_vs_n.svg" <<'PY' || shoal_fail "steps_vs_n.svg is not an SVG with both series"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
lines = root.findall("{http://www.w3.org/2000/svg}polyline")
sys.exit(0 if root.tag.endswith("svg") and len(lines) == 2 else 1)
PY

assert_bench_left_nothing "$out"
shoal_pass "bench.sh --quick: $rows figures, table, JSON and SVG well-formed, nothing left running"
