#!/usr/bin/env bash
# deploy/hosts/launch-host.sh --mcap: the observer of that host writes run.mcap. A lock-step run of
# six robots of static.yaml over three launch-host.sh "hosts" on loopback: one runs the world and
# the agents, one an observer with --mcap, one an observer without. The --mcap observer's run.mcap
# must pass the MCAP reference reader checks against the run directory it wrote
# (viz/mcap_reader/check_run_mcap.cjs: structure and CRCs, every message decoded, one WorldState
# per step of trajectories.csv) and hold every step of the run (world.json); the other observer
# writes no run.mcap, and both record the same trajectories.
# Exit 77 (CTest SKIP) as mcap_reference_reader.sh (the npm registry unreachable and the reader
# packages not installed).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
: "${SHOAL_BIN:?SHOAL_BIN must name the bin directory of the build (run the test through ctest)}"
: "${SHOAL_SOURCE:?SHOAL_SOURCE must name the source tree (run the test through ctest)}"
source "$here/../lib.sh"
command -v jq > /dev/null || shoal_fail "jq is required"
shoal_require_bins shoal-world shoal-agent shoal-observer
source "$here/../viz/mcap_reader/setup.sh"
dir=$(shoal_test_dir hosts-launch-host-mcap)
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
# The observers first: the world starts stepping once its agents are there.
launch with-mcap --roles observer --mcap
launch without-mcap --roles observer
launch swarm --roles world,agents --agents all --scenario "$scenario" --start-timeout 60
for name in swarm with-mcap without-mcap; do
  rc=0
  wait "${launcher[$name]}" || rc=$?
  ((rc == 0)) || { tail -5 "$dir/$name.err" >&2; shoal_fail "launch-host.sh ($name) exited $rc"; }
done
shoal_assert_no_leftovers "$domain"

m=$dir/with-mcap
steps=$(jq .steps "$dir/swarm/world.json")
((steps > 0)) || shoal_fail "the world ran no step"
[[ -s $m/run.mcap ]] || shoal_fail "launch-host.sh --mcap: the observer wrote no run.mcap"
grep -q "wrote $m/run.mcap" "$m/logs/observer.log" || shoal_fail "the observer's log does not say it wrote run.mcap"
[[ ! -e $dir/without-mcap/run.mcap ]] || shoal_fail "the observer of the host without --mcap wrote run.mcap"
[[ ! -e $dir/swarm/run.mcap ]] || shoal_fail "the host without an observer wrote run.mcap"
# Every step, once per robot, in the record the MCAP file is checked against.
(($(wc -l < "$m/trajectories.csv") == 6 * steps + 1)) \
  || shoal_fail "trajectories.csv has $(($(wc -l < "$m/trajectories.csv") - 1)) rows for $steps steps of 6 robots"
cmp "$m/trajectories.csv" "$dir/without-mcap/trajectories.csv" || shoal_fail "the two observers recorded different trajectories"
check_run_mcap "$m" > "$dir/check.log" 2>&1 || { cat "$dir/check.log" >&2; shoal_fail "run.mcap does not pass the reference reader checks"; }
cat "$dir/check.log"
# check_run_mcap.cjs matches one WorldState per time of trajectories.csv: so many steps are in run.mcap.
times=$(tail -n +2 "$m/trajectories.csv" | cut -d, -f1 | sort -u | wc -l)
((times == steps)) || shoal_fail "trajectories.csv has $times step times, world.json says $steps steps"
shoal_log "MEASURED run.mcap: $(stat -c %s "$m/run.mcap") bytes, $(grep -o '[0-9]* records, [0-9]* channels, [0-9]* messages' "$dir/check.log") for $steps steps of 6 robots"
shoal_pass "launch-host.sh --mcap: run.mcap passes the reference reader and holds all $steps steps; without --mcap no run.mcap"
