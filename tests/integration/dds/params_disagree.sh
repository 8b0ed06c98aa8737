#!/usr/bin/env bash
# The agents' R_s must be the scenario's: every view carries what the world
# enforces, and an agent whose parameters say otherwise refuses at its first
# view (exit 2, naming both values) instead of planning with a range the
# world does not sense. Each hello carries the agent's values, so the world
# warns at the start barrier; it counts the refusers lost and ends the run;
# the launcher fails; nothing is left running. An arena too large for the
# agents' map is refused the same way.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir dds-params-disagree)
mkdir -p "$dir"

cat > "$dir/two.yaml" <<'YAML'
name: two
arena: {width: 20, height: 10}
t_max: 2
sensing_range: 8
threats:
  - position: [2, 2]
robots:
  - id: 1
    position: [10, 5]
  - id: 2
    position: [12, 5]
YAML
printf 'sensing_range: 7\n' > "$dir/short_sight.yaml"

"$SHOAL_SOURCE/deploy/launch-local.sh" "$dir/two.yaml" --out "$dir/run" --domain "$domain" --bin "$SHOAL_BIN" \
  --params "$dir/short_sight.yaml" --step-timeout 1 > "$dir/launch.log" 2>&1 &
launcher=$!
shoal_track "$launcher"
shoal_track_pidfile "$dir/run/logs/pids"
wait "$launcher"
rc=$?
shoal_assert_no_leftovers "$domain"
((rc != 0)) || shoal_fail "the launcher succeeded although the agents' R_s is not the scenario's"
for id in 1 2; do
  log=$dir/run/logs/agent-$id.log
  grep -qF "refusing to run: the parameters and the world disagree: sensing_range: 7 m in the agent's parameters, 8 m in the scenario" "$log" \
    || shoal_fail "agent $id did not refuse naming both values: $(grep -i -m3 'error\|refus' "$log")"
  grep -qE "agent-$id exited with 2 " "$dir/launch.log" || shoal_fail "agent $id did not exit 2: $(grep "agent-$id" "$dir/launch.log")"
  grep -qF "agent $id: its parameters say sensing_range 7 m, max_speed 1.4 m/s; the scenario 8 m, 1.4 m/s: it will refuse to run" \
    "$dir/run/logs/world.log" || shoal_fail "the world did not warn about agent $id: $(grep -m3 warn "$dir/run/logs/world.log")"
done
shoal_pass "the world warned and both agents refused R_s 7 m against the scenario's 8 m (exit 2); the launcher failed; nothing left"

# An arena too large for an Escape robot's map at the agents' cell size:
# each agent refuses at its first view (exit 2, saying why and what fits).
sed 's/width: 20, height: 10/width: 1500, height: 1500/' "$dir/two.yaml" > "$dir/vast.yaml"
"$SHOAL_SOURCE/deploy/launch-local.sh" "$dir/vast.yaml" --out "$dir/vast" --domain "$domain" --bin "$SHOAL_BIN" \
  --step-timeout 1 > "$dir/vast-launch.log" 2>&1 &
launcher=$!
shoal_track "$launcher"
shoal_track_pidfile "$dir/vast/logs/pids"
wait "$launcher"
rc=$?
shoal_assert_no_leftovers "$domain"
((rc != 0)) || shoal_fail "the launcher succeeded although the agents cannot hold the arena's map"
for id in 1 2; do
  grep -qF "refusing to run: the arena (1500 m x 1500 m) needs 2250000 neurons" "$dir/vast/logs/agent-$id.log" \
    || shoal_fail "agent $id did not refuse the vast arena: $(grep -i -m3 'error\|refus' "$dir/vast/logs/agent-$id.log")"
  grep -qE "agent-$id exited with 2 " "$dir/vast-launch.log" || shoal_fail "agent $id did not exit 2: $(grep "agent-$id" "$dir/vast-launch.log")"
done
shoal_pass "both agents refused a 1500 m arena (2.25e6 neurons at 1 m cells, limit 1e6) at their first view (exit 2)"
