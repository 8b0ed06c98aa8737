#!/usr/bin/env bash
# A crashed agent is contained: deploy/launch-local.sh --restart-crashed 1.
# During a real-time launch agent 3 gets SIGSEGV (exit 139, as the crash seen
# at secure teardown). The launcher keeps its backtrace
# (logs/agent-3.backtrace-1.txt), starts it again once 5 s later, the new participant
# claims robot 3 back (world.json: lost, then rejoined; no robot lost at the
# end) and the launcher exits 0. A second crash of the same agent is not
# restarted (the limit is 1): that run ends with exit 1 and robot 3 lost.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
shoal_require_bins shoal-world shoal-agent shoal-observer
command -v gdb > /dev/null || shoal_fail "gdb is required (deploy/install-deps.sh installs it)"
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir faults-crash-restart)
launcher_pid="" run=""
on_exit() {
  local rc=$?
  [[ -n $launcher_pid ]] && shoal_stop_pids 10 "$launcher_pid"
  [[ -n $run && -f $run/logs/pids ]] && shoal_stop_pids 5 $(cut -d' ' -f1 "$run/logs/pids")
  exit $rc
}
trap on_exit EXIT
pid_of() { awk -v n="$1" '$2 == n { p = $1 } END { print p }' "$run/logs/pids"; }
wait_for() {  # FILE REGEX SECONDS
  local i
  for ((i = 0; i < $3 * 10; i++)); do
    grep -Eq -- "$2" "$1" 2> /dev/null && return 0
    sleep 0.1
  done
  return 1
}

launch() {  # NAME CRASHES
  run=$dir/$1
  SHOAL_BIN=$SHOAL_BIN "$SHOAL_SOURCE/deploy/launch-local.sh" "$SHOAL_SOURCE/deploy/scenarios/static.yaml" \
    --domain "$domain" --out "$run" --realtime --rate 2 --step-timeout 1 --restart-crashed 1 > "$run.launch.log" 2>&1 &
  launcher_pid=$!
  wait_for "$run/logs/world.log" "agents ready" 60 || shoal_fail "$1: the run never started"
  sleep 1
  kill -SEGV "$(pid_of agent-3)"
  if (($2 > 1)); then
    wait_for "$run.launch.log" "restarting agent-3" 60 || shoal_fail "$1: agent 3 was not restarted"
    wait_for "$run/logs/world.log" "agent 3 answers again" 60 || shoal_fail "$1: the restarted agent 3 never rejoined"
    kill -SEGV "$(pid_of agent-3)"
  fi
  rc=0
  wait "$launcher_pid" || rc=$?
  launcher_pid=""
}

launch once 1
((rc == 0)) || { tail -n 20 "$run.launch.log" >&2; shoal_fail "the launcher exited $rc after one contained crash"; }
grep -q "agent-3 exited with 139" "$run.launch.log" || shoal_fail "the crash is not in the launcher's log"
grep -q "restarting agent-3 in 5 s (restart 1 of at most 1)" "$run.launch.log" || shoal_fail "no restart in the launcher's log"
grep -q "agent-3 restarts over UDP only" "$run.launch.log" || shoal_fail "the restarted agent did not come back over UDP only"
grep -q -- "--- crashing thread" "$run/logs/agent-3.backtrace-1.txt" || shoal_fail "the crash's backtrace was not kept"
jq -e '.started and .lost_robots == [] and ([.losses[] | select(.robot == 3 and .rejoined_step != null)] | length == 1)' \
  "$run/world.json" > /dev/null || shoal_fail "robot 3 was not lost then rejoined: $(jq -c '{lost_robots, losses}' "$run/world.json")"
shoal_pass "agent 3 crashed (139), was restarted once, rejoined; no robot lost; launcher exit 0; backtrace kept"

launch twice 2
((rc == 1)) || { tail -n 20 "$run.launch.log" >&2; shoal_fail "the launcher exited $rc after a second crash, not 1"; }
(($(grep -c "restarting agent-3" "$run.launch.log") == 1)) || shoal_fail "agent 3 was restarted more than once"
jq -e '.lost_robots == [3]' "$run/world.json" > /dev/null || shoal_fail "robot 3 is not lost after its second crash"
shoal_pass "a second crash is not restarted (limit 1): launcher exit 1, robot 3 lost"
