#!/usr/bin/env bash
# Test 3: during a 13-agent run (with the debug topics on), a silent test
# participant discovers every endpoint on the domain and checks that each
# agent has exactly its own sensor reader, cmd writer and debug writer, the
# world only its per-agent and record topics, and the observer no writer.
# Control: an audit that is not told about the debug writers must flag each
# of them, so the audit can see an extra endpoint.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer shoal-audit
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir dds-isolation-audit)
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml

audit=("$SHOAL_BIN/shoal-audit" --domain "$domain" --scenario "$scenario" --expect-world --expect-observer
       --timeout 60 --settle 1)
"${audit[@]}" --debug-all --json "$dir/audit.json" > "$dir/audit.out" 2> "$dir/audit.log" &
audit_pid=$!
"${audit[@]}" --json "$dir/control.json" > "$dir/control.out" 2> "$dir/control.log" &
control_pid=$!
shoal_track "$audit_pid" "$control_pid"

# Real time at 4x keeps every process on the domain for several seconds.
"$SHOAL_SOURCE/deploy/launch-local.sh" "$scenario" --out "$dir/run" --domain "$domain" --bin "$SHOAL_BIN" \
  --debug --realtime --rate 4 > "$dir/launch.log" 2>&1 &
launcher=$!
shoal_track "$launcher"
shoal_track_pidfile "$dir/run/logs/pids"

wait "$audit_pid"
audit_rc=$?
wait "$control_pid"
control_rc=$?
wait "$launcher"
launch_rc=$?
shoal_assert_no_leftovers "$domain"

((launch_rc == 0)) || shoal_fail "the run failed ($launch_rc), see $dir/launch.log"
cat "$dir/audit.out" >&2
((audit_rc == 0)) || shoal_fail "isolation audit failed: $(jq -c .violations "$dir/audit.json")"
agents=$(jq '[.participants[] | select(.name | startswith("shoal-agent-"))] | length' "$dir/audit.json")
((agents == 13)) || shoal_fail "the audit saw $agents agent participants, expected 13"
for id in $(seq 1 13); do
  jq -e --arg n "shoal-agent-$id" --arg id "$id" '
    [.participants[] | select(.name == $n)] | length == 1 and
    (.[0].readers | sort) == ["rt/shoal/agent_\($id)/sensor"] and
    (.[0].writers | sort) == (["rt/shoal/agent_\($id)/cmd", "rt/shoal/agent_\($id)/debug"] | sort)' \
    "$dir/audit.json" > /dev/null || shoal_fail "agent $id: endpoints differ from its own three"
done

((control_rc == 1)) || shoal_fail "the control audit did not flag the undeclared debug writers (exit $control_rc)"
flagged=$(jq '[.violations[] | select(test("shoal-agent-[0-9]+ .*writers .*debug"))] | length' "$dir/control.json")
((flagged == 13)) || shoal_fail "the control audit flagged $flagged of 13 debug writers"
shoal_pass "13 agents with exactly their own endpoints; the control audit caught all 13 extra writers"
