#!/usr/bin/env bash
# The observer writes run.mcap itself: a distributed lock-step run of
# static.yaml with landscapes (launch-local.sh --mcap --debug, which passes
# --mcap to shoal-observer). Its run.mcap must pass the MCAP reference reader
# checks against the run directory the same observer wrote
# (mcap_reader/check_run_mcap.cjs: structure, CRCs, every CDR message decoded
# by Foxglove's ROS 2 decoder and equal to trajectories.csv, run_info.json and
# landscapes.jsonl, rosbag2's offered QoS), and hold the same records,
# channels and messages as what shoal-plot --mcap writes from that directory
# (one implementation). When run.mcap cannot be written the observer logs it
# and the run fails; without --mcap the observer writes no run.mcap.
# Exit 77 (CTest SKIP) as mcap_reference_reader.sh.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
here=$(cd "$(dirname "$0")" && pwd)
trap shoal_on_exit EXIT
shoal_require_bins shoal-world shoal-agent shoal-observer shoal-plot
source "$here/mcap_reader/setup.sh"
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir viz-mcap-observer)
scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml

run() {  # LABEL [launch-local options...]
  local label=$1
  shift
  "$SHOAL_SOURCE/deploy/launch-local.sh" "$scenario" --out "$dir/$label" --domain "$domain" --bin "$SHOAL_BIN" \
    "$@" > "$dir/$label.launch.log" 2>&1 &
  local launcher=$!
  shoal_track "$launcher"
  shoal_track_pidfile "$dir/$label/logs/pids"
  wait "$launcher" || shoal_fail "$label: distributed run failed (see $dir/$label.launch.log)"
  shoal_assert_no_leftovers "$domain"
}

run with-mcap --mcap --debug
[[ -s $dir/with-mcap/run.mcap ]] || shoal_fail "shoal-observer --mcap wrote no run.mcap"
grep -q "wrote .*run.mcap" "$dir/with-mcap/logs/observer.log" || shoal_fail "the observer's log does not say it wrote run.mcap"
[[ -s $dir/with-mcap/landscapes.jsonl ]] || shoal_fail "the run recorded no landscapes (--debug)"
check_run_mcap "$dir/with-mcap" || shoal_fail "the observer's run.mcap does not pass the reference reader checks"

# shoal-plot --mcap of the same directory: the same channels and messages, read
# back from the CSV/JSON files (whose t has 10 significant digits, so time_s
# may differ in its last bits from the observer's, which has the world's value).
cp -r "$dir/with-mcap" "$dir/replotted"
rm "$dir/replotted/run.mcap"
"$SHOAL_BIN/shoal-plot" "$dir/replotted" --mcap --log-level warn || shoal_fail "shoal-plot --mcap failed"
check_run_mcap "$dir/replotted" > "$dir/replotted.log" || shoal_fail "shoal-plot's run.mcap of the observer's directory fails"
summary() { grep -o '[0-9]* records, [0-9]* channels, [0-9]* messages' "$1"; }
check_run_mcap "$dir/with-mcap" > "$dir/with-mcap.log"
[[ $(summary "$dir/with-mcap.log") == "$(summary "$dir/replotted.log")" ]] ||
  shoal_fail "observer: $(summary "$dir/with-mcap.log"); shoal-plot: $(summary "$dir/replotted.log")"
[[ $(stat -c %s "$dir/with-mcap/run.mcap") == $(stat -c %s "$dir/replotted/run.mcap") ]] ||
  shoal_fail "the observer's run.mcap and shoal-plot's differ in size"

# run.mcap that cannot be written (a directory is in its place): the observer must say so and fail.
mkdir -p "$dir/unwritable/run.mcap"
"$SHOAL_SOURCE/deploy/launch-local.sh" "$scenario" --out "$dir/unwritable" --domain "$domain" --bin "$SHOAL_BIN" --mcap \
  > "$dir/unwritable.launch.log" 2>&1 &
launcher=$!
shoal_track "$launcher"
shoal_track_pidfile "$dir/unwritable/logs/pids"
wait "$launcher" && shoal_fail "the run succeeded although the observer could not write run.mcap"
shoal_assert_no_leftovers "$domain"
grep -q "cannot write .*run.mcap" "$dir/unwritable/logs/observer.log" ||
  shoal_fail "the observer did not log that run.mcap could not be written"
[[ -s $dir/unwritable/summary.json ]] || shoal_fail "the observer lost the rest of the run directory"

run without-mcap
[[ -s $dir/without-mcap/trajectories.csv ]] || shoal_fail "the run without --mcap recorded nothing"
[[ ! -e $dir/without-mcap/run.mcap ]] || shoal_fail "the observer wrote run.mcap without --mcap"

message="the observer's run.mcap ($(summary "$dir/with-mcap.log"), $(stat -c %s "$dir/with-mcap/run.mcap") bytes) passes the reference reader, as shoal-plot --mcap of its directory does"
rm -rf "$dir"  # about 45 MB of recordings; kept when the test fails
shoal_pass "$message"
