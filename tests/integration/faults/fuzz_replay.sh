#!/usr/bin/env bash
# The fuzz targets without libFuzzer (shoal-fuzz-replay, any compiler): each
# target runs its seed corpus and then generated inputs for a bounded time;
# an input running over --input-timeout (10 s) fails and is saved too.
#   controller  random bytes -> random SensorView sequences (5 methods)
#   scenario    mutations of the paper scenarios and tests/data/bad/scenario
#   params      mutations of the default parameters and tests/data/bad/params
# A property violation aborts the runner (non-zero exit) after saving the
# input; the input counts are printed. FUZZ_SECONDS (default 20) per target.
set -uo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-fuzz-replay
dir=$(shoal_test_dir faults-fuzz-replay)
seconds=${FUZZ_SECONDS:-20}
src=$SHOAL_SOURCE

run_target() {  # TARGET SEEDS...
  local target=$1 out rc
  shift
  out=$("$SHOAL_BIN/shoal-fuzz-replay" --target "$target" --random 100000000 --max-seconds "$seconds" --seed $RANDOM \
    --crash-file "$dir/crash-$target.bin" "$@" 2>&1)
  rc=$?
  echo "$out" | tail -3 >&2
  ((rc == 0)) || shoal_fail "$target: a property was violated (input saved in $dir/crash-$target.bin)"
  grep -q "no property violated" <<< "$out" || shoal_fail "$target: the runner did not finish"
  local n
  n=$(grep -oP 'files \+ \K[0-9]+(?= generated)' <<< "$out")
  ((n > 0)) || shoal_fail "$target: no generated input ran"
  shoal_log "MEASURED replay $target: $(grep -oP 'fuzz-replay \S+: \K.*(?=, no property)' <<< "$out")"
}

# A hang is a finding: an input over --input-timeout (here 1 us, so the
# first seed file) fails the run and is saved for replay.
first=$(find "$src/deploy/scenarios" -type f | sort | head -1)
"$SHOAL_BIN/shoal-fuzz-replay" --target scenario --input-timeout 0.000001 --crash-file "$dir/slow.bin" "$first" \
  > "$dir/slow.log" 2>&1 && shoal_fail "an input over --input-timeout did not fail the run"
grep -q "longer than --input-timeout" "$dir/slow.log" || shoal_fail "no timeout message: $(tail -2 "$dir/slow.log")"
cmp -s "$first" "$dir/slow.bin" || shoal_fail "the slow input was not saved to --crash-file"

run_target controller
run_target scenario "$src/deploy/scenarios" "$src/tests/data/bad/scenario"
run_target params "$src/deploy/params" "$src/tests/data/bad/params"
shoal_pass "controller, scenario and params targets: no property violated in ${seconds} s each"
