#!/usr/bin/env bash
# deploy/hosts/launch-host.sh --anonymous-names: every process of that host announces a random
# participant name (--participant-name anonymous), not its role. Three launch-host.sh "hosts" on
# loopback, six robots of static.yaml, lock-step: host A (--anonymous-names) runs the world, an
# observer and agents 1-5; host B (plain) an observer; host C (plain) agent 6, started last, so
# that everything else waits in discovery while an outsider looks: shoal-audit, without
# credentials, lists each participant's name and endpoints (the method of security/metadata.sh).
# The endpoints say which participant is which (a plain run's topic names carry robot ids):
#   - host B's observer is seen as shoal-observer (the outsider can read a role name);
#   - the world, host A's observer and agents 1-5 each announce p + 16 hex digits, all distinct,
#     no role and no robot id;
# then agent 6 starts, the run completes on every host, host A's observer records every step of
# the six robots, the same as host B's, and the trajectories equal a plain run's (lock-step).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
: "${SHOAL_BIN:?SHOAL_BIN must name the bin directory of the build (run the test through ctest)}"
: "${SHOAL_SOURCE:?SHOAL_SOURCE must name the source tree (run the test through ctest)}"
source "$here/../lib.sh"
command -v jq > /dev/null || shoal_fail "jq is required"
shoal_require_bins shoal-world shoal-agent shoal-observer shoal-audit
dir=$(shoal_test_dir hosts-launch-host-anonymous-names)
cleanup() {
  local rc=$?
  shoal_stop_tracked 5
  [[ ${KEEP_WORK:-0} == 1 || $rc != 0 ]] && echo "work directory kept: $dir" >&2 || rm -rf "$dir"
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"

scenario=$dir/six.yaml
awk '/^robots:/ {print; r = 1; next} r && /^  - \{id: ([7-9]|1[0-9]),/ {next} {r = r && /^  - /; print}' \
  "$SHOAL_SOURCE/deploy/scenarios/static.yaml" > "$scenario"
(($("$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error | wc -l) == 6)) \
  || shoal_fail "could not cut the scenario to six robots"

declare -A launcher=()
launch() {  # launch NAME ARGS...: one host's launch-host.sh in the background, its files in $dir/NAME
  local name=$1
  shift
  "$SHOAL_SOURCE/deploy/hosts/launch-host.sh" --domain "$domain" --bin "$SHOAL_BIN" --out "$dir/$name" "$@" \
    > "$dir/$name.out" 2> "$dir/$name.err" &
  launcher[$name]=$!
  shoal_track $!
}
wait_launcher() {
  local rc=0
  wait "${launcher[$1]}" || rc=$?
  ((rc == 0)) || { tail -5 "$dir/$1.err" >&2; shoal_fail "launch-host.sh ($1) exited $rc"; }
}

# The plain reference run (one host).
launch plain --roles world,observer,agents --agents all --scenario "$scenario"
wait_launcher plain
shoal_assert_no_leftovers "$domain"

launch B --roles observer
launch A --anonymous-names --roles world,observer,agents --agents 1-5 --scenario "$scenario" --start-timeout 60
# The outsider: the names and endpoints it discovers once discovery has been quiet for 2 s; again
# while some participant of the eight waiting is not seen yet (a slow start on a loaded machine).
audit=$dir/audit.json
for attempt in 1 2 3; do
  "$SHOAL_BIN/shoal-audit" --domain "$domain" --allow-unknown --timeout 20 --settle 2 --json "$audit" \
    > "$dir/audit.out" 2> "$dir/audit.log" &
  pid=$!
  shoal_track $pid
  wait $pid
  [[ -s $audit ]] || shoal_fail "shoal-audit wrote nothing: $(tail -3 "$dir/audit.log")"
  seen=$(jq '[.participants[] | select(.name != "shoal-audit" and ((.readers // []) + (.writers // []) | any(test("shoal/"))))] | length' "$audit")
  ((seen >= 8)) && break
  shoal_log "audit $attempt: $seen of the 8 waiting participants seen; looking again"
done
((seen == 8)) || shoal_fail "the audit saw $seen participants with shoal endpoints, not 8: $(jq -c '[.participants[].name]' "$audit")"
launch C --roles agents --agents 6
for name in A B C; do wait_launcher "$name"; done
shoal_assert_no_leftovers "$domain"

# Who is who, by endpoints: agent k writes its command topic, the world the world state.
name_of() {  # name_of JQ_FILTER_ON_PARTICIPANT: the names of the participants it selects
  jq -r "[.participants[] | select($1) | .name] | .[]" "$audit"
}
writes() { echo "(.writers // []) | any(test(\"$1\"))"; }
reads() { echo "(.readers // []) | any(test(\"$1\"))"; }
observers=$(name_of "($(reads 'shoal/world/state')) and ($(writes 'shoal/world/state') | not)")
[[ $(grep -c . <<< "$observers") == 2 ]] || shoal_fail "the audit saw these observers: $(echo $observers)"
[[ $(grep -cx shoal-observer <<< "$observers") == 1 ]] \
  || shoal_fail "not exactly one observer (host B's, plain) is seen as shoal-observer: $(echo $observers)"
anonymous=$(grep -vx shoal-observer <<< "$observers")
world=$(name_of "$(writes 'shoal/world/state')")
[[ $(grep -c . <<< "$world") == 1 ]] || shoal_fail "the audit saw $(grep -c . <<< "$world") world participants"
anonymous+=$'\n'$world
for id in 1 2 3 4 5; do
  agent=$(name_of "$(writes "shoal/agent_$id/cmd")")
  [[ $(grep -c . <<< "$agent") == 1 ]] || shoal_fail "the audit saw no single writer of agent $id's commands: $(echo $agent)"
  anonymous+=$'\n'$agent
done
bad=$(grep -Ev '^p[0-9a-f]{16}$' <<< "$anonymous" || true)
[[ -z $bad ]] || shoal_fail "host A's participants announce names that are not random: $(echo $bad)"
bad=$(grep -Ei 'world|observer|agent|shoal' <<< "$anonymous" || true)
[[ -z $bad ]] || shoal_fail "host A's participant names reveal a role: $(echo $bad)"
(($(sort -u <<< "$anonymous" | wc -l) == 7)) || shoal_fail "host A's seven participants share names: $(echo $anonymous)"
shoal_pass "in discovery: host B's observer is shoal-observer; host A's world, observer and agents 1-5 are $(echo $anonymous | tr ' ' ,)"

# The run: complete, every step of every robot recorded by the anonymous host, as the plain run.
a=$dir/A
steps=$(jq .steps "$a/world.json")
jq -e '.complete == true' "$a/summary.json" > /dev/null || shoal_fail "host A's observer says the run is not complete"
(($(wc -l < "$a/trajectories.csv") == 6 * steps + 1)) \
  || shoal_fail "host A's trajectories.csv has $(($(wc -l < "$a/trajectories.csv") - 1)) rows for $steps steps of 6 robots"
cmp "$a/trajectories.csv" "$dir/B/trajectories.csv" || shoal_fail "host A's and host B's observers recorded different trajectories"
cmp "$a/trajectories.csv" "$dir/plain/trajectories.csv" || shoal_fail "the trajectories differ from the plain run's"
shoal_pass "the run completed ($steps steps, 6 robots), recorded by the anonymous observer as by the plain one and as the plain run"
