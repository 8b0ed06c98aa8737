#!/usr/bin/env bash
# The world never trusts a command. Robot 5's agent is shoal-fault-agent: the
# real controller, whose answers it corrupts (tests/rigs/fault_agent/fault_plan.hpp).
# (1) Values, every 7th step in turn: NaN heading, infinite speed, NaN alpha,
#     a mode outside the enumeration -> zero speed and a logged rejection;
#     1e6 m/s -> clamped to V_max; -5 m/s -> clamped to 0; a 200 kB sample
#     -> read as any other. The world's state stays finite, the run completes.
# (2) Commands the world must ignore, one kind per step in turn: one for the
#     next step, one for the previous step, one naming robot 999 (outside the
#     scenario), one naming robot 6, each beside the honest answer -> all
#     ignored, each counted as often as sent and recorded, and the trajectories
#     are byte-identical to shoal-sim's.
# (3) An agent for id 999, which the scenario does not have: nothing listens to
#     it, the run is byte-identical, and it gives up (exit 1) without a view.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
source "$here/run.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-sim shoal-world shoal-agent shoal-observer shoal-fault-agent
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir faults-hostile-commands)
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
victim=5 every=7
"$SHOAL_BIN/shoal-sim" --scenario "$scenario" --out "$dir/sim" --quiet --no-pictures || shoal_fail "shoal-sim failed"

run_with_fault_agent() {  # RUN FAULT-AGENT-ARGS...
  local run=$1 id pid rc
  shift
  agent_pid=() fault_pid=()
  faults_start_observer "$run"
  for id in $(faults_robot_ids "$scenario"); do
    if ((id == victim)); then
      faults_start_fault_agent "$run" "fault-agent-$victim" "$victim" "$@"
    else
      faults_start_agent "$run" "$id"
    fi
  done
  faults_start_world "$run" "$scenario" --step-timeout 5
  for pid in "$world_pid" "${agent_pid[@]}" "${fault_pid[@]}" "$observer_pid"; do
    faults_wait_exit "$pid" 180; rc=$?
    ((rc == 0)) || shoal_fail "$(basename "$run"): process $pid exited $rc"
  done
  shoal_assert_no_leftovers "$domain"
  jq -e '(.lost_robots | length) == 0 and .reason != "interrupted"' "$run/world.json" > /dev/null \
    || shoal_fail "$(basename "$run"): the run did not complete cleanly"
  faults_assert_finite "$run"
}

# speed of robot ID at step K in a run's trajectories
speed_at() {
  awk -F, -v id="$2" -v k="$3" -v dt="$(jq .dt_s "$1/run_info.json")" \
    'NR > 1 && $2 == id && int($1 / dt + 0.5) == k { print $6 }' "$1/trajectories.csv"
}

# (1)
values=(nan-heading inf-speed nan-alpha bad-mode oversized-speed negative-speed huge-sample)
run=$dir/values
run_with_fault_agent "$run" --faults "$(IFS=,; echo "${values[*]}")" --every "$every" --from-step 1
steps=$(jq .steps "$run/summary.json")
for ((turn = 0; 1 + turn * every < steps; turn++)); do
  k=$((1 + turn * every))
  fault=${values[$((turn % ${#values[@]}))]}
  speed=$(speed_at "$run" "$victim" "$k")
  events=$(awk -F, -v id="$victim" -v k="$k" '$2 == k && $4 == id { print $3 }' "$run/events.csv" | sort -u | tr '\n' ' ')
  case $fault in
    nan-heading | inf-speed | nan-alpha | bad-mode)
      [[ $speed == 0 && $events == *command_rejected* ]] \
        || shoal_fail "step $k $fault: speed $speed, events '$events' (want 0 and command_rejected)" ;;
    oversized-speed)
      [[ $speed == 1.4 && $events == *command_clamped* ]] \
        || shoal_fail "step $k $fault: speed $speed, events '$events' (want 1.4 and command_clamped)" ;;
    negative-speed)
      [[ $speed == 0 && $events == *command_clamped* ]] \
        || shoal_fail "step $k $fault: speed $speed, events '$events' (want 0 and command_clamped)" ;;
    huge-sample)
      [[ $events != *command_rejected* ]] || shoal_fail "step $k $fault: the world rejected a valid command" ;;
  esac
done
rejected=$(grep -c "command_rejected,$victim," "$run/events.csv")
clamped=$(grep -c "command_clamped,$victim," "$run/events.csv")
others=$(awk -F, -v id="$victim" '($3 == "command_rejected" || $3 == "command_clamped") && $4 != id' "$run/events.csv" | wc -l)
((others == 0)) || shoal_fail "commands of honest agents were rejected or clamped"
shoal_log "values: $turn faulty steps of $steps, $rejected rejected, $clamped clamped; state finite"

# (2)
run=$dir/ignored
run_with_fault_agent "$run" --faults future-step,past-step,foreign-id,other-robot-id --other-robot 6
cmp -s "$dir/sim/trajectories.csv" "$run/trajectories.csv" \
  || shoal_fail "ignored: a command the world should have ignored changed the run"
ignored=$(jq -c .ignored_commands "$run/world.json")
# The four faults are taken in turn, one per view (--every 1 --from-step 0):
# views k = 0 .. steps-1 with k % 4 == 0 carry a future-step command, 1 a
# past-step one (counted late), 2 and 3 a wrong id. Each must be counted once:
# at most one fewer (the run's ends), more only by views the world sent again
# (the agent repeats its answers to a repeated view).
steps=$(jq .steps "$run/summary.json")
resent=$(jq '.resent_views // 0' "$run/world.json")
for kind in future_step:0 late:1 wrong_id:2,3; do
  name=${kind%%:*} residues=${kind#*:}
  want=$(awk -v n="$steps" -v r="$residues" 'BEGIN { split(r, m, ","); c = 0
    for (k = 0; k < n; k++) for (i in m) if (k % 4 == m[i]) c++; print c }')
  got=$(jq ".ignored_commands.$name" "$run/world.json")
  ((got >= want - 1 && got <= want + resent)) \
    || shoal_fail "ignored: $got $name commands counted, $want sent ($steps steps, $resent views resent): $ignored"
done
grep -q "command_rejected,$victim,.*command for step [0-9]* at step [0-9]*: ignored" "$run/events.csv" \
  || shoal_fail "ignored: no record of a future-step command"
grep -q "command_rejected,$victim,.*command names robot 999: ignored" "$run/events.csv" \
  || shoal_fail "ignored: no record of the command for robot 999"
grep -q "command_rejected,$victim,.*command names robot 6: ignored" "$run/events.csv" \
  || shoal_fail "ignored: no record of the command for robot 6"
shoal_log "ignored: trajectories byte-identical to shoal-sim; world.json ignored_commands $ignored"

# (3)
run=$dir/outsider
agent_pid=() fault_pid=()
faults_start_fault_agent "$run" outsider 999 --impostor --start-timeout 15
faults_start_run "$run" "$scenario"
for pid in "$world_pid" "${agent_pid[@]}" "$observer_pid"; do
  faults_wait_exit "$pid" 180; rc=$?
  ((rc == 0)) || shoal_fail "outsider: process $pid exited $rc"
done
faults_wait_exit "${fault_pid[outsider]}" 30; rc=$?
((rc == 1)) || shoal_fail "outsider: the agent for id 999 exited $rc, expected 1 (no view)"
grep -q "no view within" "$run/logs/outsider.log" || shoal_fail "outsider: it got a view"
shoal_assert_no_leftovers "$domain"
cmp -s "$dir/sim/trajectories.csv" "$run/trajectories.csv" || shoal_fail "outsider: the run changed"
shoal_pass "NaN/inf/bad mode rejected (speed 0), oversized and negative clamped, state finite; wrong-step," \
  "foreign-id and outsider commands ignored with byte-identical trajectories"
