#!/usr/bin/env bash
# Test 2: a distributed lock-step run writes a trajectories.csv byte-identical
# to shoal-sim's for the same scenario, parameters and method: for every paper
# scenario with the default method, and for one scenario with another method
# and a parameters file.
set -uo pipefail
source "$(dirname "$0")/../lib.sh"
trap shoal_on_exit EXIT
shoal_require_bins shoal-sim shoal-world shoal-agent shoal-observer
shoal_alloc_domain domain || shoal_fail "no DDS domain id free"
dir=$(shoal_test_dir dds-equivalence)

# A parameters file that differs from the defaults, so passing it matters.
params=$dir/params.yaml
printf 'adaptive:\n  stride: 0.05\n' > "$params"

compare() {  # LABEL SCENARIO METHOD [PARAMS]
  local label=$1 scenario=$2 method=$3 p=${4:-}
  [[ -f $scenario ]] || shoal_fail "scenario $scenario does not exist"
  local args=(--method "$method")
  [[ -n $p ]] && args+=(--params "$p")
  "$SHOAL_BIN/shoal-sim" --scenario "$scenario" --out "$dir/$label/sim" --quiet "${args[@]}" \
    || shoal_fail "$label: shoal-sim failed"
  "$SHOAL_SOURCE/deploy/launch-local.sh" "$scenario" --out "$dir/$label/dds" --domain "$domain" \
    --bin "$SHOAL_BIN" "${args[@]}" > "$dir/$label.launch.log" 2>&1 &
  local launcher=$!
  shoal_track "$launcher"
  shoal_track_pidfile "$dir/$label/dds/logs/pids"
  wait "$launcher" || shoal_fail "$label: distributed run failed (see $dir/$label.launch.log)"
  shoal_assert_no_leftovers "$domain"
  local sim=$dir/$label/sim/trajectories.csv dds=$dir/$label/dds/trajectories.csv
  [[ -s $sim && -s $dds ]] || shoal_fail "$label: missing trajectories"
  if ! cmp -s "$sim" "$dds"; then
    diff <(head -c 100000 "$sim") <(head -c 100000 "$dds") | head -5 >&2
    shoal_fail "$label: trajectories differ ($(wc -l < "$sim") vs $(wc -l < "$dds") lines)"
  fi
  [[ $(jq -r .params_sha256 "$dir/$label/sim/summary.json") == $(jq -r .params_sha256 "$dir/$label/dds/summary.json") ]] \
    || shoal_fail "$label: the runs used different parameters"
  shoal_pass "$label: $(($(wc -l < "$dds") - 1)) rows byte-identical"
}

for name in static moving new-threats; do
  compare "$name" "$SHOAL_SOURCE/deploy/scenarios/$name.yaml" shoal
done
compare static-zhao-params "$SHOAL_SOURCE/deploy/scenarios/static.yaml" zhao "$params"
