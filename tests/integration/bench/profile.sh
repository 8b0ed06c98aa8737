#!/usr/bin/env bash
# Given the built tools and perf, when deploy/bench.sh --quick --profile runs the N = 13
# lock-step section, then it writes, for shoal and for the bare harness, CPU ms per step of
# the world, the agents and the observer, with positive world and agent figures; the
# accounting closes (every role, other processes and idle together are the machine's CPUs
# times the stepping phase's wall time, within 15 %); shoal's agents' samples name the
# shoal-agent binary; and no process it started is still running.
set -uo pipefail
source "$SHOAL_SOURCE/tests/integration/lib.sh"
source "$SHOAL_SOURCE/tests/integration/bench/bench_lib.sh"
shoal_require_bins shoal-world shoal-agent shoal-observer shoal-dds-harness shoal-bench-sizes
command -v perf > /dev/null || shoal_fail "perf is not installed (deploy/install-deps.sh installs linux-perf)"
tmp=$(mktemp -d)
trap 'rc=$?; shoal_stop_tracked 5; rm -rf "$tmp"; exit $rc' EXIT

run_bench "$tmp/bench" --quick --profile --sections lockstep --ns 13

out=$tmp/bench
[[ -s $out/lockstep/profile.md ]] || shoal_fail "no lockstep/profile.md"
for who in shoal harness; do
  for role in world agents observer idle; do
    jq -e --arg k "profile_13_${who}_${role}_cpu_ms_per_step" '.figures | has($k)' "$out/bench.json" > /dev/null \
      || shoal_fail "no figure profile_13_${who}_${role}_cpu_ms_per_step"
  done
  for role in world agents; do
    v=$(jq --arg k "profile_13_${who}_${role}_cpu_ms_per_step" '.figures[$k]' "$out/bench.json")
    python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) > 0 else 1)" "$v" \
      || shoal_fail "$who $role: $v ms/step, expected > 0"
  done
done

# The accounting: profile_classes.py over the same recording, every role summed.
cpus=$(nproc)
for who in shoal harness; do
  if [[ $who == shoal ]]; then
    report=$out/lockstep/shoal-13/world.json pids=$out/lockstep/shoal-13/logs/pids
    from=$(jq .stepping_began_epoch_s "$report")
  else
    report=$out/lockstep/harness-13/world.json pids=$out/pids
    from=$(jq .ready_epoch_s "$report")
  fi
  json=$(python3 "$SHOAL_SOURCE/tools/bench/profile_classes.py" --data "$out/lockstep/$who-13.perf" --pids "$pids" \
    --freq 999 --from "$from" --seconds "$(jq .run_wall_s "$report")" --steps "$(jq .steps "$report")") \
    || shoal_fail "profile_classes.py failed for $who"
  python3 - "$json" "$cpus" "$(jq .run_wall_s "$report")" "$(jq .steps "$report")" <<'PY' || shoal_fail "$who: the CPU accounting does not close: $json"
import json, sys
j, cpus, wall, steps = json.loads(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
total = sum(j[r] for r in ("world", "agents", "observer", "discovery", "other", "idle"))
expected = cpus * wall * 1000.0 / steps
print(f"sum of roles {total:.3f} ms/step, {cpus} CPUs x wall = {expected:.3f} ms/step", file=sys.stderr)
sys.exit(0 if abs(total - expected) <= 0.15 * expected else 1)
PY
done
grep -q "agents' samples by shared object: .*shoal-agent" "$out/lockstep/profile.md" \
  || shoal_fail "shoal's agents' samples do not name shoal-agent: $(cat "$out/lockstep/profile.md")"

assert_bench_left_nothing "$out"
shoal_pass "bench.sh --profile: CPU per step by role for shoal and the harness, accounting closes"
