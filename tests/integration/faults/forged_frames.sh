#!/usr/bin/env bash
# The observer records a debug frame only under the robot of the topic it came
# on, and only when the frame names that robot and its map is within the
# accepted size. Robot 5's agent is shoal-fault-agent --forged-frames: every
# 100th step it writes, on its own debug topic, its honest frame, a frame
# naming robot 6 (activity 777) and a frame claiming a 65536 x 65536 map.
# Every other agent is shoal-agent --debug. Expected: landscapes.jsonl has no
# 777, robot 6's frames are its own, robot 5's honest frames are in, the
# forgeries are counted as refused in debug_frames.json and logged, and
# debug_frames.json says every frame of every robot is in.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
source "$here/run.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer shoal-fault-agent
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir faults-forged-frames)
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
run=$dir/run victim=5 other=6 every=100

faults_start_observer "$run"
for id in $(faults_robot_ids "$scenario"); do
  if ((id == victim)); then
    faults_start_fault_agent "$run" "fault-agent-$victim" "$victim" --forged-frames --forged-every "$every" \
      --other-robot "$other"
  else
    faults_start_agent "$run" "$id" --debug --debug-every "$every"
  fi
done
faults_start_world "$run" "$scenario" --step-timeout 5
for pid in "$world_pid" "${agent_pid[@]}" "${fault_pid[@]}" "$observer_pid"; do
  faults_wait_exit "$pid" 180; rc=$?
  ((rc == 0)) || shoal_fail "process $pid exited $rc"
done
shoal_assert_no_leftovers "$domain"

steps=$(jq .steps "$run/world.json")
[[ -f $run/landscapes.jsonl && -f $run/debug_frames.json ]] || shoal_fail "no landscapes.jsonl or debug_frames.json"
marked=$(jq -c 'select(.activity | any(. == 777))' "$run/landscapes.jsonl" | wc -l)
((marked == 0)) || shoal_fail "$marked forged frame(s) recorded"
huge=$(jq -c 'select(.width > 4096 or .height > 4096)' "$run/landscapes.jsonl" | wc -l)
((huge == 0)) || shoal_fail "$huge oversized frame(s) recorded"
for id in "$victim" "$other"; do
  first=$(jq --argjson id "$id" '.robots[] | select(.robot == $id) | .first_step' "$run/debug_frames.json")
  [[ $first =~ ^[0-9]+$ ]] || shoal_fail "robot $id: no frame recorded"
  expected=$(( (steps - 1 - first) / every + 1 ))
  got=$(jq -c --argjson id "$id" 'select(.id == $id)' "$run/landscapes.jsonl" | wc -l)
  ((got == expected)) || shoal_fail "robot $id: $got frames recorded, $expected expected"
done
# Two forgeries on every forged step, from step 0 (they need no map).
forged=$(( 2 * ((steps - 1) / every + 1) ))
jq -e --argjson v "$victim" --argjson n "$forged" '.complete == true and .missing == 0 and .period_steps == '"$every"'
    and (.robots[] | select(.robot == $v) | .refused == $n)
    and ([.robots[] | select(.robot != $v) | .refused] | add) == 0' "$run/debug_frames.json" > /dev/null \
  || shoal_fail "debug_frames.json: $(jq -c . "$run/debug_frames.json")"
grep -q "debug frame on robot $victim's topic refused: frame names robot $other" "$run/logs/observer.log" \
  || shoal_fail "the observer did not log the forged frame"
grep -q "debug frame on robot $victim's topic refused: map of 4294967296 cells" "$run/logs/observer.log" \
  || shoal_fail "the observer did not log the oversized frame"
shoal_pass "$forged forged frames of robot $victim refused and logged; the honest frames of robots $victim and" \
  "$other recorded ($steps steps); debug_frames.json complete"
