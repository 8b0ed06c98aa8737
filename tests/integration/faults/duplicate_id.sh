#!/usr/bin/env bash
# Two agents with the same id: a real shoal-agent --id 5 (the twin) starts
# beside agent 5, before the world; and while the first of them to answer
# drives robot 5, a third process joins as shoal-agent-5 and commands robot 5
# at full speed every step (an impostor). (The twin used to join mid-run, after
# the impostor; a lock-step run can end before a late participant matches, and
# then the twin waited for views that never came.) The world
# accepts commands for an id from one writer only (the DDS writer GUID of the
# first that spoke): it refuses both, says why in its log and in events.csv,
# and the run's trajectories stay byte-identical to shoal-sim's.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
source "$here/run.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-sim shoal-world shoal-agent shoal-observer shoal-fault-agent
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir faults-duplicate-id)
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
run=$dir/run victim=5

"$SHOAL_BIN/shoal-sim" --scenario "$scenario" --out "$dir/sim" --quiet --no-pictures || shoal_fail "shoal-sim failed"
faults_start_observer "$run"
for id in $(faults_robot_ids "$scenario"); do faults_start_agent "$run" "$id"; done
"$SHOAL_BIN/shoal-agent" --id "$victim" --domain "$domain" > "$run/logs/twin.log" 2>&1 &
twin=$!
shoal_track "$twin"
faults_start_world "$run" "$scenario"
faults_wait_log "$run/logs/world.log" "all 13 agents ready" 60 || shoal_fail "the run did not start"
faults_start_fault_agent "$run" impostor "$victim" --impostor
faults_wait_log "$run/logs/impostor.log" "first view" 30 || shoal_fail "the impostor never got a view"

faults_wait_exit "$world_pid" 180; rc=$?
((rc == 0)) || shoal_fail "the world exited $rc"
for pid in "${agent_pid[@]}" "${fault_pid[impostor]}" "$twin" "$observer_pid"; do
  faults_wait_exit "$pid" 60; rc=$?
  ((rc == 0)) || shoal_fail "process $pid exited $rc ($(ps -o args= -p "$pid" 2> /dev/null))"
done
shoal_assert_no_leftovers "$domain"

refusals=$(grep -c "agent $victim: refusing cmd writer .* another writer drives robot $victim" "$run/logs/world.log")
((refusals == 2)) || shoal_fail "the world logged $refusals refusals for robot $victim, expected 2 (impostor, twin)"
why=$(grep -c "command_rejected,$victim,.*refused: robot is driven by writer .*one writer per robot id" "$run/events.csv")
((why == 2)) || shoal_fail "events.csv records $why refused writers for robot $victim, expected 2"
foreign=$(jq .ignored_commands.foreign_writer "$run/world.json")
impostor_views=$(grep -oP 'done after \K[0-9]+' "$run/logs/impostor.log")
((foreign >= impostor_views)) || shoal_fail "only $foreign commands refused, the impostor answered $impostor_views views"
cmp -s "$dir/sim/trajectories.csv" "$run/trajectories.csv" \
  || shoal_fail "robot $victim obeyed another writer: trajectories differ from shoal-sim's"
shoal_pass "2 second writers for robot $victim refused ($foreign commands), reason logged and recorded;" \
  "trajectories byte-identical to shoal-sim"
