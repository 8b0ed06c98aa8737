#!/usr/bin/env bash
# Self-describing types: during a 13-agent run, shoal-dynamic-reader,
# which has no compiled shoal types, learns the types of
# rt/shoal/agent_1/sensor and rt/shoal/world/state from discovery
# (TypeInformation, then the type lookup service), subscribes and decodes
# samples. check_dynamic_reader.py: robot_id of the topic, step >= 0, the
# scenario's arena, one state per robot, positions finite and inside the
# arena, and the decoded robot states equal trajectories.csv exactly.
# Control: on a domain where a writer of rt/shoal/agent_1/sensor announces
# no type information (shoal-secure-probe, real type name, no type objects),
# the reader sees the writer but must fail: nothing is decoded by name alone.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer shoal-dynamic-reader shoal-secure-probe
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
shoal_alloc_domain control_domain || shoal_fail "no second DDS domain id free"
dir=$(shoal_test_dir dds-dynamic-types)
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
robots=$("$SHOAL_BIN/shoal-world" --scenario "$scenario" --list-robots --log-level error | wc -l)

# Started first: it must find the types while the run is on.
"$SHOAL_BIN/shoal-dynamic-reader" --domain "$domain" --count 5 --timeout 60 \
  > "$dir/reader.jsonl" 2> "$dir/reader.log" &
reader=$!
"$SHOAL_BIN/shoal-dynamic-reader" --domain "$control_domain" --topic rt/shoal/agent_1/sensor --timeout 8 \
  > "$dir/control.jsonl" 2> "$dir/control.log" &
control=$!
"$SHOAL_BIN/shoal-secure-probe" --domain "$control_domain" --write rt/shoal/agent_1/sensor --duration 10 \
  > "$dir/probe.json" 2> "$dir/probe.log" &
probe=$!
shoal_track "$reader" "$control" "$probe"

# Real time at 4x keeps the world on the domain for about 12 s: a lock-step run
# can be over (about 2 s) before a loaded machine has finished discovery.
"$SHOAL_SOURCE/deploy/launch-local.sh" "$scenario" --out "$dir/run" --domain "$domain" --bin "$SHOAL_BIN" \
  --realtime --rate 4 > "$dir/launch.log" 2>&1 &
launcher=$!
shoal_track "$launcher"
shoal_track_pidfile "$dir/run/logs/pids"
wait "$launcher"
launch_rc=$?
wait "$reader"
reader_rc=$?
wait "$control"
control_rc=$?
wait "$probe"
shoal_assert_no_leftovers "$domain"

((launch_rc == 0)) || { tail -20 "$dir/launch.log" >&2; shoal_fail "the run failed ($launch_rc), logs in $dir/run/logs"; }
for f in "$dir"/run/logs/*.log; do
  grep -q -E "Segmentation fault|core dumped|Aborted" "$f" && shoal_fail "$(basename "$f") reports a crash"
done
jq -e '.success == true' "$dir/run/summary.json" > /dev/null || shoal_fail "the run did not succeed"
cat "$dir/reader.log" >&2
((reader_rc == 0)) || shoal_fail "shoal-dynamic-reader exited $reader_rc: $(tail -1 "$dir/reader.jsonl")"
python3 "$(dirname "$0")/check_dynamic_reader.py" "$dir/reader.jsonl" "$dir/run" "$robots" 1 > "$dir/check.out"
check_rc=$?
cat "$dir/check.out" >&2
((check_rc == 0)) || shoal_fail "the decoded samples are wrong (see above)"

((control_rc == 1)) || shoal_fail "control: the reader exited $control_rc on a writer without type information"
jq -e '.summary["rt/shoal/agent_1/sensor"] | .writer_seen == true and .type_resolved == false and .samples == 0' \
  <(tail -1 "$dir/control.jsonl") > /dev/null \
  || shoal_fail "control: expected a writer seen, no type and no sample: $(tail -1 "$dir/control.jsonl")"
shoal_pass "types from discovery only: $(cat "$dir/check.out"); control without type information decoded nothing"
