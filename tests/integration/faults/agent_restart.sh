#!/usr/bin/env bash
# Agent restarted with the same id (FAULTS_MODE lockstep or realtime): agent
# 5 is killed (-9), declared lost, then started again as a new process. It
# claims its id again (its old writer is gone or the robot was released),
# its first view gives it the robot's current pose, it rebuilds its map from
# sensing (a new process remembers nothing), the world logs the rejoin, the
# robot moves again, and the run completes with every process exiting 0.
#
# The restart comes after the dead agent's participant lease (4 s, deploy/qos)
# ran out, i.e. once the world logged that its old cmd writer is gone: a
# process restarted while Fast DDS 2.9.1 still holds the dead participant
# (same host, same participant id, same ports) can stay matched without ever
# receiving data when the old one is removed (Fast-DDS #2811, #5053): seen in
# 2 of 27 restarts 1 s after the loss, none of 10 immediate ones (those
# rejoin only when the lease ends). FAULTS_RESTART_AT=lost restarts 1 s after
# the loss instead, to measure that.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
source "$here/run.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer
mode=${FAULTS_MODE:-lockstep}
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir "faults-agent-restart-$mode")
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
if [[ $mode == lockstep ]]; then
  # Lock-step runs as fast as the agents answer: static.yaml's 1200 steps took
  # 2.6 s (460 steps/s), over before the dead agent's 4 s lease ran out. A
  # t_max of 18000 steps (~20 s here) keeps the run going until the restarted
  # agent has rejoined (it does not end early: the lost robot standing near
  # the threat keeps the swarm from having escaped).
  sed -E 's/^t_max: *[0-9.]+/t_max: 1800/' "$scenario" > "$dir/static-long.yaml"
  grep -q '^t_max: 1800' "$dir/static-long.yaml" || shoal_fail "could not lengthen $scenario"
  scenario=$dir/static-long.yaml
fi
run=$dir/run victim=5
world_args=(--step-timeout 1 ${FAULTS_WORLD_ARGS:-})
[[ $mode == realtime ]] && world_args+=(--realtime --rate 4)
rejoined_re="agent $victim (answered again|answers again): rejoined"

faults_start_run "$run" "$scenario" "${world_args[@]}"
faults_wait_rows "$run" $((13 * 60)) 120 || shoal_fail "the run did not reach step 60"
kill -KILL "${agent_pid[$victim]}"
wait "${agent_pid[$victim]}" 2> /dev/null
faults_wait_log "$run/logs/world.log" "agent $victim (sent no command|silent for)" 30 \
  || shoal_fail "the world never declared agent $victim lost"
if [[ ${FAULTS_RESTART_AT:-gone} == gone ]]; then
  faults_wait_log "$run/logs/world.log" "agent $victim: its cmd writer .* is gone" 30 \
    || shoal_fail "the world never dropped the dead agent's writer"
else
  sleep 1
fi
! grep -q "run over" "$run/logs/world.log" || shoal_fail "the run ended before agent $victim could be restarted"
mv "$run/logs/agent-$victim.log" "$run/logs/agent-$victim.first.log"
restart_ms=$(faults_now_ms)
faults_start_agent "$run" "$victim" ${FAULTS_RESTART_ARGS:-}
faults_wait_log "$run/logs/world.log" "$rejoined_re" 60 || shoal_fail "the restarted agent never rejoined"
rejoin_ms=$(faults_log_ms "$run/logs/world.log" "$rejoined_re")
shoal_log "MEASURED $mode: restarted agent $victim rejoined $((rejoin_ms - restart_ms)) ms after its start"

faults_wait_exit "$world_pid" 180; rc=$?
((rc == 0)) || shoal_fail "the world exited $rc"
for id in "${!agent_pid[@]}"; do
  faults_wait_exit "${agent_pid[$id]}" 60; rc=$?
  ((rc == 0)) || shoal_fail "agent $id exited $rc"
done
faults_wait_exit "$observer_pid" 60; rc=$?
((rc == 0)) || shoal_fail "the observer exited $rc"
shoal_assert_no_leftovers "$domain"

lost_step=$(grep -oP "step \K[0-9]+(?=: agent $victim (sent no command|silent for))" "$run/logs/world.log" | head -1)
rejoin_step=$(grep -oP "step \K[0-9]+(?=: $rejoined_re)" "$run/logs/world.log" | head -1)
((rejoin_step > lost_step)) || shoal_fail "rejoined at step $rejoin_step, lost at $lost_step"
grep -q "agent_rejoined,$victim," "$run/events.csv" || shoal_fail "events.csv has no agent_rejoined for $victim"
# A rejoined robot is recorded as lost and rejoined, and is not counted lost.
jq -e --argjson v "$victim" --argjson l "$lost_step" --argjson r "$rejoin_step" \
    '.rejoins == 1 and .lost_robots == [] and (.losses | length) == 1 and .losses[0].robot == $v
     and .losses[0].lost_step == $l and .losses[0].rejoined_step == $r and .losses[0].rejoined_time_s > .losses[0].lost_time_s' \
    "$run/world.json" > /dev/null || shoal_fail "world.json: $(jq -c '{rejoins, lost_robots, losses}' "$run/world.json")"
jq -e --argjson v "$victim" '.agents_lost == [] and (.agent_losses | length) == 1 and .agent_losses[0].robot == $v
    and .agent_losses[0].rejoined_time_s > .agent_losses[0].lost_time_s' "$run/summary.json" > /dev/null \
  || shoal_fail "summary's losses: $(jq -c '{agents_lost, agent_losses}' "$run/summary.json")"
# Its first view told it where the robot stood: the pose the world holds.
line=$(grep -oP 'first view: step [0-9]+, at \([-0-9.]+, [-0-9.]+\)' "$run/logs/agent-$victim.log" | head -1)
[[ -n $line ]] || shoal_fail "the restarted agent logged no first view"
first_step=$(grep -oP 'step \K[0-9]+' <<< "$line")
fx=$(grep -oP 'at \(\K[-0-9.]+' <<< "$line")
fy=$(grep -oP ', \K[-0-9.]+(?=\))' <<< "$line")
truth=$(faults_positions_from "$run" "$victim" "$first_step" | head -1)
awk -v a="$fx" -v b="$fy" -v t="$truth" 'BEGIN { split(t, p, ","); exit !((a - p[1])^2 + (b - p[2])^2 < 1e-5) }' \
  || shoal_fail "first view after restart at ($fx, $fy), the world had robot $victim at ($truth)"
# Lost: still; rejoined: it moves again.
still=$(faults_positions_from "$run" "$victim" $((lost_step + 1)) | head -n $((rejoin_step - lost_step)) | sort -u | wc -l)
((still == 1)) || shoal_fail "robot $victim moved while lost ($still positions)"
moved=$(faults_positions_from "$run" "$victim" $((rejoin_step + 1)) | sort -u | wc -l)
((moved > 1)) || shoal_fail "robot $victim did not move after it rejoined"
jq -e '.complete == true' "$run/summary.json" > /dev/null || shoal_fail "the summary says the run is incomplete"
shoal_pass "$mode: lost at step $lost_step, restarted agent rejoined at step $rejoin_step" \
  "($((rejoin_ms - restart_ms)) ms after its start) from the world's pose ($fx, $fy); moved again; run completed"
