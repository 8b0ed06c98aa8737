#!/usr/bin/env bash
# Observer killed (-9) and restarted mid-run: the world's observer topics are
# reliable, transient-local and keep-all, so the restarted observer gets the
# whole run from step 0 and writes it completely. Its run directory is
# compared byte for byte with an undisturbed run (shoal-sim, which the
# lock-step runtime matches bit for bit): every file both write.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
source "$here/run.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-sim shoal-world shoal-agent shoal-observer
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir faults-observer-restart)
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
run=$dir/run

"$SHOAL_BIN/shoal-sim" --scenario "$scenario" --out "$dir/sim" --quiet || shoal_fail "shoal-sim failed"
faults_start_run "$run" "$scenario"
faults_wait_rows "$run" $((13 * 150)) 120 || shoal_fail "the run did not reach step 150"
kill -KILL "$observer_pid"
wait "$observer_pid" 2> /dev/null
killed_rows=$(faults_rows "$run")
mv "$run/logs/observer.log" "$run/logs/observer.first.log"
# Over UDP: a process restarted within the dead one's participant lease can
# stay matched over Fast DDS 2.9.1's shared memory without receiving anything
# (Fast-DDS #2811, #5053; seen here in 1 of 4 CI runs: matched, no RunInfo in
# the world's 10 s linger). The world keeps its default transports.
faults_start_observer "$run" --transport udp

faults_wait_exit "$observer_pid" 180; rc=$?
((rc == 0)) || shoal_fail "the restarted observer exited $rc"
faults_wait_exit "$world_pid" 60; rc=$?
((rc == 0)) || shoal_fail "the world exited $rc"
for id in "${!agent_pid[@]}"; do
  faults_wait_exit "${agent_pid[$id]}" 60; rc=$?
  ((rc == 0)) || shoal_fail "agent $id exited $rc"
done
shoal_assert_no_leftovers "$domain"

((killed_rows < $(faults_rows "$dir/sim"))) || shoal_fail "the observer was killed only after the run ended"
compared=0
for f in "$dir"/sim/*; do
  name=$(basename "$f")
  [[ $name == params.yaml ]] && continue  # launch-local writes it, not the observer
  [[ -f $run/$name ]] || shoal_fail "the restarted observer wrote no $name"
  cmp -s "$f" "$run/$name" || shoal_fail "$name differs from the undisturbed run's"
  compared=$((compared + 1))
done
shoal_pass "killed after $((killed_rows / 13)) steps, restarted: $compared files byte-identical to the undisturbed run" \
  "($(jq .steps "$run/summary.json") steps)"
