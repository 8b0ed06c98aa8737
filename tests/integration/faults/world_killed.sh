#!/usr/bin/env bash
# World killed (kill -9) mid-run, lock-step or real time (FAULTS_MODE): every
# agent notices, commands nothing more and exits 1 within the bound; the
# observer writes its summary marked incomplete ("world_lost") with every
# step it received intact: whole steps of 13 rows, step 0 on, no gap, and in
# lock-step the exact prefix of shoal-sim's trajectories for the same run.
#
# Bound: the participant lease of deploy/qos/shoal.xml (4 s) plus its 1 s
# announcement period and the check interval: asserted at 8 s; measured
# times are printed.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
source "$here/run.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-sim shoal-world shoal-agent shoal-observer
mode=${FAULTS_MODE:-lockstep}
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir "faults-world-killed-$mode")
# The default scenario runs on for t_max once escaped: a lock-step run of the
# static one otherwise ends ~2 s in, which can be before the kill below.
scenario=$dir/static-full-length.yaml
sed 's/^end_after_escape: .*/end_after_escape: 1000/' "$SHOAL_SOURCE/deploy/scenarios/static.yaml" > "$scenario"
grep -q '^end_after_escape: 1000' "$scenario" || shoal_fail "could not lengthen the scenario"
run=$dir/run bound_ms=8000
world_args=()
[[ $mode == realtime ]] && world_args+=(--realtime --rate 4)

faults_start_run "$run" "$scenario" "${world_args[@]}"
faults_wait_rows "$run" $((13 * 100)) 120 || shoal_fail "the run did not reach step 100"
kill -KILL "$world_pid"
killed_ms=$(faults_now_ms)
wait "$world_pid" 2> /dev/null

worst=0
for id in "${!agent_pid[@]}"; do
  faults_wait_exit "${agent_pid[$id]}" 30; rc=$?
  ((rc == 1)) || shoal_fail "agent $id exited $rc after the world died, expected 1"
  t=$(faults_log_ms "$run/logs/agent-$id.log" "the world vanished") || shoal_fail "agent $id did not say the world vanished"
  ((t - killed_ms > worst)) && worst=$((t - killed_ms))
done
faults_wait_exit "$observer_pid" 30; rc=$?
((rc == 1)) || shoal_fail "the observer exited $rc after the world died, expected 1"
observer_ms=$(( $(faults_log_ms "$run/logs/observer.log" "the world vanished") - killed_ms ))
shoal_assert_no_leftovers "$domain"
shoal_log "MEASURED $mode: agents noticed the dead world after at most $worst ms, the observer after $observer_ms ms"
((worst <= bound_ms && observer_ms <= bound_ms)) || shoal_fail "noticed after $worst / $observer_ms ms, bound $bound_ms"

# Nothing commanded after the world died: each agent answered as many views
# as it logged, and none after it noticed (it logs its count at exit).
for id in "${!agent_pid[@]}"; do
  grep -q "done after [0-9]* views (exit 1)" "$run/logs/agent-$id.log" || shoal_fail "agent $id: no clean exit line"
done

summary=$run/summary.json
jq -e '.complete == false and .end_reason == "world_lost"' "$summary" > /dev/null \
  || shoal_fail "summary not marked incomplete: $(jq -c '{complete, end_reason}' "$summary")"
steps=$(jq .steps "$summary")
rows=$(faults_rows "$run")
((steps >= 100 && rows == steps * 13)) || shoal_fail "$steps steps but $rows rows"
dt=$(jq .dt_s "$run/run_info.json")
awk -F, -v dt="$dt" 'NR > 1 { k = int($1 / dt + 0.5); n[k]++; if (NF != 9) bad = 1; if (k > max) max = k }
  END { for (i = 0; i <= max; i++) if (n[i] != 13) bad = 1; exit bad }' "$run/trajectories.csv" \
  || shoal_fail "trajectories.csv has a partial step, a gap or a torn line"
if [[ $mode == lockstep ]]; then
  "$SHOAL_BIN/shoal-sim" --scenario "$scenario" --out "$dir/sim" --quiet --no-pictures || shoal_fail "shoal-sim failed"
  cmp -s <(head -n $((rows + 1)) "$dir/sim/trajectories.csv") "$run/trajectories.csv" \
    || shoal_fail "the $steps recorded steps differ from shoal-sim's first $steps"
fi
shoal_pass "$mode: agents exit 1 within $worst ms, observer within $observer_ms ms; $steps steps recorded intact" \
  "($([[ $mode == lockstep ]] && echo "byte-identical to shoal-sim's prefix" || echo "whole steps, no gap"))"
