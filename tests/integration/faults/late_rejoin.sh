#!/usr/bin/env bash
# Real time: an agent that answers every view a tick late (a slow host) is live, not lost; once it
# was silent long enough to be declared lost, its late answers must make it rejoin. Before the
# fix only a fresh answer (for the current tick) counted as a rejoin, so an agent that was live
# while a tick late stayed lost for good once a pause had it declared lost, however it kept
# answering (found by reading the loop; a world run without the fix fails this test). Agent 5 is
# shoal-fault-agent --faults late
# (every command stamped with the previous step), stopped with SIGSTOP for 3 s (step timeout 1 s)
# and continued.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
source "$here/run.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer shoal-fault-agent
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir faults-late-rejoin)
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
run=$dir/run victim=5
faults_start_observer "$run"
for id in $(faults_robot_ids "$scenario"); do
  if ((id == victim)); then
    faults_start_fault_agent "$run" late "$id" --faults late --every 1 --from-step 0
  else
    faults_start_agent "$run" "$id"
  fi
done
faults_start_world "$run" "$scenario" --realtime --rate 4 --step-timeout 1

faults_wait_rows "$run" $((13 * 60)) 120 || shoal_fail "the run did not reach step 60"
grep -Eq "agent $victim (sent no command|silent for)" "$run/logs/world.log" \
  && shoal_fail "agent $victim, answering every view a tick late, was declared lost before it stopped"
kill -STOP "${fault_pid[late]}"
faults_wait_log "$run/logs/world.log" "agent $victim silent for" 30 || { kill -CONT "${fault_pid[late]}"; shoal_fail "agent $victim was never declared lost"; }
sleep 1
cont_ms=$(faults_now_ms)
kill -CONT "${fault_pid[late]}"
faults_wait_log "$run/logs/world.log" "agent $victim answers again: rejoined" 20 \
  || shoal_fail "agent $victim, answering again a tick late, never rejoined"
rejoin_ms=$(faults_log_ms "$run/logs/world.log" "agent $victim answers again: rejoined")
shoal_log "MEASURED: late agent $victim rejoined $((rejoin_ms - cont_ms)) ms after SIGCONT"

faults_wait_exit "$world_pid" 180; rc=$?
((rc == 0)) || shoal_fail "the world exited $rc"
for id in "${!agent_pid[@]}"; do
  faults_wait_exit "${agent_pid[$id]}" 60; rc=$?
  ((rc == 0)) || shoal_fail "agent $id exited $rc"
done
faults_wait_exit "${fault_pid[late]}" 60
faults_wait_exit "$observer_pid" 60; rc=$?
((rc == 0)) || shoal_fail "the observer exited $rc"
jq -e --argjson v "$victim" '.lost_robots == [] and .rejoins == 1 and (.losses | length) == 1 and .losses[0].robot == $v' \
  "$run/world.json" > /dev/null || shoal_fail "world.json: $(jq -c '{lost_robots, rejoins, losses}' "$run/world.json")"
grep -q "agent_rejoined,$victim," "$run/events.csv" || shoal_fail "events.csv has no agent_rejoined for $victim"
shoal_pass "a tick-late agent stayed live, was lost while stopped, and rejoined a tick late ($((rejoin_ms - cont_ms)) ms)"
