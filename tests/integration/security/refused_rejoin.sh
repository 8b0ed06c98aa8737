#!/usr/bin/env bash
# Agents refused again and again: two agents whose credentials come from
# another CA than the world's keep being refused (the world logs each failed
# authentication), find their handshake stalled, join again as new
# participants (after 5, 10, 20 s pending, and after 15 s with no world: six
# times in 90 s), and at their start timeout exit 1 cleanly:
# no hang, no signal. This is the path that once deadlocked (a rejoin deleting
# the replaced participant while Fast DDS's event thread held its lock) and,
# at teardown after about 170 refused authentications, once crashed with
# SIGSEGV: the two agents take several hundred refusals here. It
# also caught a hang: an agent deleting its own, still refused participant at
# its start timeout deadlocked inside Fast DDS (1 of 2 agents, first run), so
# a secure agent that never got a view now leaves it behind like a rejoin. A
# crash leaves gdb's backtrace of every thread in the test's log; a hang is
# attached to before it is killed. The world, refusing all along, is still
# running and ends on SIGTERM.
TEST_NAME=security_refused_rejoin
source "$(dirname "$0")/common.sh"
source "$SHOAL_SOURCE/deploy/lib/crash_capture.sh"
require_secure_runtime

readonly START_TIMEOUT_S=${REFUSED_START_TIMEOUT_S:-90}

make_credentials 2 "$WORK/ours"
make_credentials 2 "$WORK/theirs"
cat > "$WORK/two.yaml" << 'EOF'
name: two
arena: {width: 70, height: 70}
t_max: 20
threats:
  - {position: [15, 15]}
robots:
  - {id: 1, position: [20, 20]}
  - {id: 2, position: [23, 21]}
EOF

mkdir -p "$WORK/cores/world" "$WORK/cores/agent-1" "$WORK/cores/agent-2"
(shoal_exec_with_cores "$WORK/cores/world" "$SHOAL_BIN/shoal-world" --scenario "$WORK/two.yaml" --lockstep \
  --secure "$WORK/ours" --domain "$DOMAIN" --start-timeout $((START_TIMEOUT_S + 60)) --out "$WORK/run") \
  > "$WORK/world.log" 2>&1 &
world=$!
BG_PIDS+=("$world")
declare -A agent
for id in 1 2; do
  (shoal_exec_with_cores "$WORK/cores/agent-$id" "$SHOAL_BIN/shoal-agent" --id "$id" --secure "$WORK/theirs" \
    --domain "$DOMAIN" --start-timeout "$START_TIMEOUT_S") > "$WORK/agent-$id.log" 2>&1 &
  agent[$id]=$!
  BG_PIDS+=("${agent[$id]}")
done
t0=$(date +%s.%N)

# agent_outcome ID: waits (start timeout + 30 s at most) and checks the exit.
agent_outcome() {
  local id=$1 pid=${agent[$1]} rc i
  for ((i = 0; i < (START_TIMEOUT_S + 30) * 10; i++)); do
    kill -0 "$pid" 2> /dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2> /dev/null; then
    shoal_backtrace_live "$pid" "$WORK/agent-$id.hang.txt" || true
    cat "$WORK/agent-$id.hang.txt" >&2 2> /dev/null || true
    fail "agent $id still runs $((START_TIMEOUT_S + 30)) s after it started (start timeout $START_TIMEOUT_S s): a hang"
  fi
  rc=0
  wait "$pid" || rc=$?
  if shoal_crash_signal "$rc"; then
    # gdb needs the program's path to name the frames (a bare name gave only "??").
    shoal_backtrace_from_core "$SHOAL_BIN/shoal-agent" "$WORK/cores/agent-$id" "$WORK/agent-$id.backtrace.txt" || true
    cat "$WORK/agent-$id.backtrace.txt" >&2 2> /dev/null || true
    # What the process printed last: an assertion or an uncaught exception names itself there.
    echo "--- agent $id: last lines of its log" >&2
    tail -n 15 "$WORK/agent-$id.log" >&2
    fail "agent $id died of signal $((rc - 128)) (exit $rc) after $(grep -c 'joining again' "$WORK/agent-$id.log") rejoins"
  fi
  ((rc == 1)) || { tail -n 5 "$WORK/agent-$id.log" >&2; fail "agent $id exited $rc, expected 1 (start timeout)"; }
}
agent_outcome 1
agent_outcome 2
elapsed=$(echo "$(date +%s.%N) - $t0" | bc -l)

for id in 1 2; do
  log=$WORK/agent-$id.log
  grep -q "no view from the world within" "$log" || fail "agent $id did not give up at its start timeout: $(tail -n 1 "$log")"
  n=$(grep -c "joining again as a new participant" "$log" || true)
  ((n >= 5)) || fail "agent $id joined again $n times in $START_TIMEOUT_S s (expected 5 or more: stalls after 5, 10, 20 s pending, up to 3 with no world after 15 s)"
  grep -q "exit 1 without deleting the participant(s) left behind" "$log" ||
    fail "agent $id deleted a participant mid-handshake (it deadlocked so once)"
  echo "agent $id: $n rejoins, exit 1"
done
refusals=$(grep -c "failed authentication" "$WORK/world.log" || true)
((refusals >= 100)) || fail "the world logged $refusals failed authentications (expected 100 or more)"
pass "2 agents of another CA: refused $refusals times, rejoined, both exited 1 after $(printf %.1f "$elapsed") s (start timeout $START_TIMEOUT_S s): no hang, no crash"

kill -0 "$world" 2> /dev/null || fail "the world ended while it was refusing the agents"
grep -q "agents ready" "$WORK/world.log" && fail "the world started a run with agents it had refused"
kill -TERM "$world"
rc=0
for ((i = 0; i < 150; i++)); do kill -0 "$world" 2> /dev/null || break; sleep 0.1; done
kill -0 "$world" 2> /dev/null && fail "the world did not end within 15 s of SIGTERM"
wait "$world" || rc=$?
shoal_crash_signal "$rc" && {
  shoal_backtrace_from_core "$SHOAL_BIN/shoal-world" "$WORK/cores/world" "$WORK/world.backtrace.txt" || true
  cat "$WORK/world.backtrace.txt" >&2 2> /dev/null || true
  echo "--- world: last lines of its log" >&2
  tail -n 15 "$WORK/world.log" >&2
  fail "the world died of signal $((rc - 128)) on SIGTERM"
}
pass "the world, after $refusals refusals, ended on SIGTERM (exit $rc)"
