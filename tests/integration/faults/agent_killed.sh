#!/usr/bin/env bash
# Agent killed (kill -9) mid-run, in lock-step and in real time (FAULTS_MODE):
# the world notices within the stated bound, marks the robot lost (it stands
# still where it was and stays a visible body in its neighbours' views), logs
# the event, the run goes on to its end, and the observer's summary counts it.
#
# Bound: lock-step, the step timeout (1 s here) plus one step; real time, the
# silence limit (the same --step-timeout) plus one tick. Asserted with 1.5 s
# of slack for a loaded CI machine; the measured time is printed.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
source "$here/run.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer
mode=${FAULTS_MODE:-lockstep}
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir "faults-agent-killed-$mode")
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
run=$dir/run victim=5 timeout_s=1
world_args=(--step-timeout "$timeout_s")
[[ $mode == realtime ]] && world_args+=(--realtime --rate 4)

faults_start_observer "$run"
for id in $(faults_robot_ids "$scenario"); do
  faults_start_agent "$run" "$id" --record-views "$run/views-$id.csv"
done
faults_start_world "$run" "$scenario" "${world_args[@]}"

faults_wait_rows "$run" $((13 * 60)) 120 || shoal_fail "the run did not reach step 60"
kill -KILL "${agent_pid[$victim]}"
killed_ms=$(faults_now_ms)
faults_wait_log "$run/logs/world.log" "agent $victim (sent no command|silent for)" 30 \
  || shoal_fail "the world never declared agent $victim lost"
noticed_ms=$(faults_log_ms "$run/logs/world.log" "agent $victim (sent no command|silent for)")
detect_ms=$((noticed_ms - killed_ms))
bound_ms=$((timeout_s * 1000 + 1500))
shoal_log "MEASURED $mode: kill -9 of agent $victim noticed after $detect_ms ms (bound $bound_ms ms)"

faults_wait_exit "$world_pid" 180; rc=$?
((rc == 0)) || shoal_fail "the world exited $rc"
for id in "${!agent_pid[@]}"; do
  [[ $id == "$victim" ]] && continue
  faults_wait_exit "${agent_pid[$id]}" 60; rc=$?
  ((rc == 0)) || shoal_fail "agent $id exited $rc"
done
faults_wait_exit "$observer_pid" 60; rc=$?
((rc == 0)) || shoal_fail "the observer exited $rc"
shoal_assert_no_leftovers "$domain"

((detect_ms >= 0 && detect_ms <= bound_ms)) || shoal_fail "detection took $detect_ms ms, bound $bound_ms ms"
lost_step=$(grep -oP "step \K[0-9]+(?=: agent $victim (sent no command|silent for))" "$run/logs/world.log" | head -1)
# No live agent is ever declared lost (silence counts only once an agent could answer).
others=$(grep -oP "step [0-9]+: agent \K[0-9]+(?= (sent no command|silent for))" "$run/logs/world.log" | grep -vx "$victim")
[[ -z $others ]] || shoal_fail "live agent(s) declared lost: $(echo $others)"
[[ $(jq -c .lost_robots "$run/world.json") == "[$victim]" ]] || shoal_fail "world.json lost_robots is not [$victim]"
jq -e --argjson v "$victim" '.losses | length == 1 and .[0].robot == $v and .[0].rejoined_step == null
    and .[0].lost_step == '"$lost_step" "$run/world.json" > /dev/null \
  || shoal_fail "world.json losses: $(jq -c .losses "$run/world.json")"
jq -e --argjson v "$victim" '.agents_lost == [$v] and (.agent_losses | length) == 1' "$run/summary.json" > /dev/null \
  || shoal_fail "summary's losses: $(jq -c '{agents_lost, agent_losses}' "$run/summary.json")"
grep -q "agent_lost,$victim," "$run/events.csv" || shoal_fail "events.csv has no agent_lost for $victim"
jq -e '.complete == true and .lost_members >= 1' "$run/summary.json" > /dev/null \
  || shoal_fail "summary does not count the lost robot: $(jq -c '{complete, lost_members}' "$run/summary.json")"
steps=$(jq .steps "$run/summary.json")
((steps == $(jq .steps "$run/world.json"))) || shoal_fail "observer and world disagree on the steps"
((steps > lost_step + 10)) || shoal_fail "the run did not go on after the loss (ended at step $steps)"
# It stands still from the step it was declared lost on (rows hold the pose at the start of a step).
positions=$(faults_positions_from "$run" "$victim" $((lost_step + 1)) | sort -u | wc -l)
((positions == 1)) || shoal_fail "lost robot $victim moved after step $lost_step ($positions positions)"
# ... and stays a body others see: a neighbour's view after the loss holds it, at its frozen place.
frozen=$(faults_positions_from "$run" "$victim" $((lost_step + 1)) | head -1)
seen=$(cat "$run"/views-*.csv | awk -F, -v id="$victim" -v k="$lost_step" -v fx="${frozen%,*}" -v fy="${frozen#*,}" \
  '$6 == "robot" && $7 == id && $1 > k && $8 == fx && $9 == fy' | wc -l)
((seen > 0)) || shoal_fail "no neighbour sensed lost robot $victim at $frozen after step $lost_step"
shoal_pass "$mode: agent $victim noticed after $detect_ms ms (<= $bound_ms), lost at step $lost_step, stood still," \
  "seen $seen times by neighbours; run completed ($steps steps)"
