#!/usr/bin/env bash
# A crashed process leaves its backtrace. During a real-time launch
# (deploy/launch-local.sh) agent 3 gets SIGSEGV and agent 4 SIGABRT, as the
# crashes seen in secure starts did (exit 139 and 134). The launcher must
# report both crashes with their signal, write logs/agent-3.backtrace.txt and
# logs/agent-4.backtrace.txt from their cores (gdb: the crashing thread, then
# every thread, with shoal-agent's frames), remove the cores, and the run must
# go on without them to its end (the world declares them lost). The control:
# agents that were not hit leave no backtrace.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
shoal_require_bins shoal-world shoal-agent shoal-observer
command -v gdb > /dev/null || shoal_fail "gdb is required (deploy/install-deps.sh installs it)"
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir faults-crash-backtrace)
run=$dir/run
launcher_pid=""
on_exit() {
  local rc=$?
  [[ -n $launcher_pid ]] && shoal_stop_pids 10 "$launcher_pid"
  [[ -f $run/logs/pids ]] && shoal_stop_pids 5 $(cut -d' ' -f1 "$run/logs/pids")
  exit $rc
}
trap on_exit EXIT

SHOAL_BIN=$SHOAL_BIN "$SHOAL_SOURCE/deploy/launch-local.sh" "$SHOAL_SOURCE/deploy/scenarios/static.yaml" \
  --domain "$domain" --out "$run" --realtime --rate 4 --step-timeout 1 > "$dir/launch.log" 2>&1 &
launcher_pid=$!
for ((i = 0; i < 600; i++)); do
  grep -q "agents ready" "$run/logs/world.log" 2> /dev/null && break
  sleep 0.1
done
grep -q "agents ready" "$run/logs/world.log" 2> /dev/null || shoal_fail "the run never started"
sleep 1
pid_of() { awk -v n="$1" '$2 == n { print $1 }' "$run/logs/pids"; }
kill -SEGV "$(pid_of agent-3)"
kill -ABRT "$(pid_of agent-4)"
rc=0
wait "$launcher_pid" || rc=$?
launcher_pid=""
((rc == 1)) || { tail -n 20 "$dir/launch.log" >&2; shoal_fail "the launcher exited $rc, not 1 (two agents failed)"; }
for v in "3 11 139" "4 6 134"; do
  read -r id sig code <<< "$v"
  grep -q "agent-$id exited with $code" "$dir/launch.log" || shoal_fail "no exit $code of agent $id in the launcher's log"
  grep -q "agent-$id crashed (signal $sig): backtrace in $run/logs/agent-$id.backtrace.txt" "$dir/launch.log" ||
    { tail -n 20 "$dir/launch.log" >&2; shoal_fail "the launcher did not report agent $id's backtrace"; }
  bt=$run/logs/agent-$id.backtrace.txt
  grep -q -- "--- crashing thread" "$bt" && grep -q "^#0 " "$bt" || { cat "$bt" >&2; shoal_fail "$bt has no frames"; }
  grep -q -- "--- all threads" "$bt" && (($(grep -c "^Thread " "$bt") >= 2)) ||
    { cat "$bt" >&2; shoal_fail "$bt does not list every thread"; }
  grep -q "shoal-agent\|shoal::" "$bt" || { cat "$bt" >&2; shoal_fail "$bt names no frame of shoal-agent"; }
  ! ls "$run/logs/cores/agent-$id"/core* > /dev/null 2>&1 || shoal_fail "agent $id's core was not removed"
  shoal_pass "agent $id (signal $sig, exit $code): backtrace of $(grep -c '^Thread ' "$bt") threads in $bt"
done
grep -q "crashing thread" "$dir/launch.log" || shoal_fail "the crashing thread's frames are not in the launcher's log"
shoal_pass "the crashing thread's frames are in the launcher's log"
ls "$run"/logs/*.backtrace.txt | grep -qv "agent-[34].backtrace" && shoal_fail "a process that was not hit left a backtrace"
[[ ! -d $run/logs/cores ]] || shoal_fail "empty core directories were left in $run/logs/cores"
jq -e '.started and (.lost_robots | sort) == [3, 4] and (.reason == "escaped" or .reason == "t_max")' "$run/world.json" > /dev/null ||
  shoal_fail "the run did not go on to its end with robots 3 and 4 lost: $(jq -c '{started, reason, lost_robots}' "$run/world.json")"
shoal_pass "the run went on to its end without robots 3 and 4"
