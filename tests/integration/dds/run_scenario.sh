#!/usr/bin/env bash
# Test 1: a 13-agent distributed lock-step run of a paper scenario completes:
# every process exits 0, the observer recorded every step, the run
# succeeds (summary.json "success": true), and launch-local.sh ends with the
# run's summary on stdout, the lines shoal-sim prints, agreeing with summary.json.
#   run_scenario.sh NAME   (deploy/scenarios/NAME.yaml)
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
trap shoal_on_exit EXIT
name=${1:?scenario name}
scenario=$SHOAL_SOURCE/deploy/scenarios/$name.yaml
[[ -f $scenario ]] || shoal_fail "scenario $scenario does not exist"
shoal_require_bins shoal-world shoal-agent shoal-observer
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir "dds-scenario-$name")
run=$dir/run

"$SHOAL_SOURCE/deploy/launch-local.sh" "$scenario" --out "$run" --domain "$domain" --bin "$SHOAL_BIN" \
  > "$dir/launch.out" 2> "$dir/launch.log" &
launcher=$!
shoal_track "$launcher"
shoal_track_pidfile "$run/logs/pids"
wait "$launcher"
rc=$?
shoal_assert_no_leftovers "$domain"
((rc == 0)) || { tail -20 "$dir/launch.log" >&2; shoal_fail "launch-local exited $rc (logs in $run/logs)"; }

robots=$("$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error | wc -l)
((robots == 13)) || shoal_fail "$name has $robots robots, the paper's runs have 13"
agent_logs=$(ls "$run"/logs/agent-*.log | wc -l)
((agent_logs == robots)) || shoal_fail "$agent_logs agent logs for $robots robots"
for f in "$run"/logs/agent-*.log; do
  grep -q "exit 0)" "$f" || shoal_fail "$(basename "$f") does not report a clean end"
done

summary=$run/summary.json
[[ -f $summary ]] || shoal_fail "no summary.json"
steps=$(jq -r .steps "$summary")
world_steps=$(jq -r .steps "$run/world.json")
[[ $steps == "$world_steps" ]] || shoal_fail "observer recorded $steps steps, world simulated $world_steps"
rows=$(($(wc -l < "$run/trajectories.csv") - 1))
((rows == steps * robots)) || shoal_fail "trajectories.csv has $rows rows, expected $steps x $robots"
jq -e '.complete == true' "$summary" > /dev/null || shoal_fail "summary says the run is incomplete"
jq -e '.success == true' "$summary" > /dev/null \
  || shoal_fail "$name did not succeed: $(jq -c '{end_reason, escape_time_s, collisions, lost_members}' "$summary")"
# The summary launch-local printed last: every line, with the values of summary.json.
j() { jq -r "$1" "$summary"; }
expected=$(
  echo "shoal run: $(j .scenario) ($(j .method)), $(j .steps) steps, ended by $(j .end_reason)"
  echo "  success          $([[ $(j .success) == true ]] && echo yes || echo no)"
  if [[ $(j .escape_time_s) == null ]]; then
    echo "  escape time      not escaped"
  else
    printf '  escape time      %.1f s\n' "$(j .escape_time_s)"
  fi
  printf '  energy           %.2f kJ\n' "$(j .energy_kj)"
  echo "  collisions       $(j .collisions) (robot $(j .robot_collisions), obstacle $(j .obstacle_collisions), wall $(j .wall_contacts))"
  echo "  lost members     $(j .lost_members)"
  printf '  min separation   %.2f m, min clearance %.2f m\n' "$(j .min_separation_m)" "$(j .min_clearance_m)"
  echo "  run directory    $run"
)
printed=$(tail -n 8 "$dir/launch.out")
[[ $printed == "$expected" ]] ||
  shoal_fail "launch-local's summary disagrees with summary.json:$(diff <(echo "$expected") <(echo "$printed") | sed 's/^/  /')"
shoal_log "launch-local printed: $(head -n 3 <<<"$printed" | tr -s ' ' | paste -sd ';')"
shoal_pass "$name: $robots agents, $steps steps, $(jq -r '"\(.steps_per_s | floor) steps/s"' "$run/world.json")"
