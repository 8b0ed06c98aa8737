#!/usr/bin/env bash
# Scaled out on simulated hosts, small: deploy/scaleout.sh with 4 agent hosts of 16 agents (64
# agent processes, explicit participant ids), a host for world, observer and Discovery Server 0,
# and a fifth host for the redundant server 1; UDPv4 only, multicast off on every link. Asserts
# from the run's own files: it completed (t_max, every step, nothing lost), every agent answered
# every view, the world's record is complete (trajectories.csv holds N x steps rows), each
# agent host carried at least one view in and one command out per agent and step, the PSS of
# every agent was sampled, and no namespace or process outlived the run.
set -uo pipefail
TEST_NAME=hosts_scaleout
: "${SHOAL_BIN:?SHOAL_BIN must name the bin directory of the build (run the test through ctest)}"
: "${SHOAL_SOURCE:?SHOAL_SOURCE must name the source tree (run the test through ctest)}"
source "$SHOAL_SOURCE/tests/integration/lib.sh"
fail() { echo "FAIL [$TEST_NAME]: $*" >&2; exit 1; }
pass() { echo "ok   [$TEST_NAME]: $*"; }
((EUID == 0)) || fail "needs root for ip netns (CI runs as root)"
for c in ip jq python3 fast-discovery-server; do command -v "$c" > /dev/null || fail "$c is required"; done
shoal_require_bins shoal-world shoal-agent shoal-observer

hosts=4 per_host=16 steps=150
n=$((hosts * per_host))
work=$(shoal_test_dir "$TEST_NAME")
run_pid=""
cleanup() {
  [[ -n $run_pid ]] && shoal_stop_pids 20 "$run_pid"
  [[ ${KEEP_WORK:-0} == 1 ]] && echo "work directory kept: $work" >&2 || rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

"$SHOAL_SOURCE/deploy/scaleout.sh" --hosts "$hosts" --agents-per-host "$per_host" --steps "$steps" --servers 2 \
  --bin "$SHOAL_BIN" --out "$work/out" > "$work/scaleout.log" 2>&1 &
run_pid=$!
rc=0
wait "$run_pid" || rc=$?
tag=shso$run_pid
run_pid=""
cat "$work/scaleout.log"
((rc == 0)) || fail "deploy/scaleout.sh exited $rc"
[[ -z $(ip netns list | awk -v p="$tag-" 'index($1, p) == 1') ]] || fail "namespaces $tag-* outlived the run"
left=$(pgrep -f -- "$work/out" || true)
[[ -z $left ]] || fail "processes of the run outlived it: $(ps -o pid=,args= -p $left)"
pass "scaleout.sh completed; its namespaces $tag-* and processes are gone"

r=$work/out/scaleout.json w=$work/out/h0/world.json
[[ $(jq -r .reason "$w") == t_max && $(jq .steps "$w") == "$steps" ]] || fail "world: $(jq -c '{reason, steps}' "$w")"
[[ $(jq '.lost_robots | length' "$w") == 0 && $(jq .missing_commands "$w") == 0 ]] || fail "world lost robots or commands"
[[ $(jq .complete "$work/out/h0/summary.json") == true ]] || fail "the observer's record is not complete"
rows=$(tail -n +2 "$work/out/h0/trajectories.csv" | wc -l)
robots=$(tail -n +2 "$work/out/h0/trajectories.csv" | cut -d, -f2 | sort -u | wc -l)
((rows == n * steps && robots == n)) || fail "trajectories.csv: $rows rows of $robots robots, not $n x $steps"
pass "world ran $steps steps to t_max with all $n robots; the record is complete ($rows trajectory rows)"
answered=$(grep -l "done after $steps views" "$work"/out/h[1-9]*/logs/agent-*.log | wc -l)
((answered == n)) || fail "only $answered of $n agents answered all $steps views"
for i in $(seq "$hosts"); do
  started=$(ls "$work/out/h$i/logs"/agent-*.log | wc -l)
  ((started == per_host)) || fail "host h$i ran $started agents, not $per_host"
done
pass "every one of the $n agents (on $hosts hosts) answered every view"

for i in $(seq "$hosts"); do
  jq -e --argjson a "$per_host" ".hosts.h$i | .udp_in_per_step >= \$a and .udp_out_per_step >= \$a and .eth0_rx_per_step >= \$a" "$r" > /dev/null \
    || fail "host h$i carried less than a view in and a command out per agent and step: $(jq -c ".hosts.h$i" "$r")"
done
jq -e --argjson n "$n" '.hosts.h0.udp_out_per_step >= $n and .hosts.h0.udp_in_per_step >= $n' "$r" > /dev/null \
  || fail "host h0 sent fewer views or received fewer commands than one per agent and step: $(jq -c .hosts.h0 "$r")"
pass "datagrams per step: $(jq -r '[.hosts | to_entries[] | "\(.key) in \(.value.udp_in_per_step | round) out \(.value.udp_out_per_step | round)"] | join(", ")' "$r")"
jq -e --argjson n "$n" '.pss.agent.count == $n and .pss.agent.per_process_mb > 0 and .pss.server.count == 2' "$r" > /dev/null \
  || fail "PSS was not sampled for all $n agents and both servers: $(jq -c .pss "$r")"
jq -r '"measure [scaleout \(.setup.agent_hosts)x\(.setup.agents_per_host)]: start-up \(.startup_s * 10 | round / 10) s, \(.steps_per_s | round) steps/s, PSS \(.pss.agent.per_process_mb * 100 | round / 100) MB per agent"' "$r"
