#!/usr/bin/env bash
# shoal-sim --set KEY=VALUE (repeatable) overrides one parameter like a line
# of a params file: it changes the run (a lower C_R escapes later), it
# wins over --params, an override equal to the default changes nothing, and a
# bad key or value, a malformed item or (with --method paper) a --set that
# switches one of shoal's rules on exits 2 with "--set KEY=VALUE: reason"
# before any run directory is written.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
source "$(dirname "${BASH_SOURCE[0]}")/sim_lib.sh"
core_setup core_sim_set

scenario=$SHOAL_SOURCE/deploy/scenarios/static.yaml
[[ -f $scenario ]] || shoal_fail "$scenario is missing"
sim() { "$SHOAL_BIN/shoal-sim" --scenario "$scenario" --no-pictures --quiet "$@"; }

sim --out "$WORK/base" || shoal_fail "the run without --set failed"
default_cr=$(sed -n 's/^  C_R: //p' "$WORK/base/params.yaml")
[[ -n $default_cr ]] || shoal_fail "no forces.C_R in the run's params.yaml"

# A weaker escape force (eq. 16: C_R also sets the Escape robot's speed): the
# run's parameters say so and the swarm escapes later. (max_speed cannot be
# the example: it must agree with the scenario's.)
sim --out "$WORK/slow" --set forces.C_R=0.7 || shoal_fail "--set forces.C_R=0.7 failed"
grep -qx "  C_R: 0.7" "$WORK/slow/params.yaml" || shoal_fail "params.yaml of the run does not hold C_R: 0.7"
base_escape=$(core_json_field "$WORK/base/summary.json" escape_time_s)
slow_escape=$(core_json_field "$WORK/slow/summary.json" escape_time_s)
[[ $base_escape != null && $slow_escape != null ]] || shoal_fail "a run did not escape ($base_escape, $slow_escape)"
awk -v a="$base_escape" -v b="$slow_escape" 'BEGIN { exit !(b > a) }' ||
  shoal_fail "C_R 0.7 escaped at $slow_escape s, not later than $base_escape s at $default_cr"
[[ $(core_json_field "$WORK/slow/summary.json" params_sha256) != $(core_json_field "$WORK/base/summary.json" params_sha256) ]] ||
  shoal_fail "summary.json names the same parameter digest with and without --set"
shoal_pass "--set forces.C_R=0.7: escape at $slow_escape s instead of $base_escape s"

# --set comes after --params; several --set apply together.
printf 'forces:\n  C_R: 1.0\n' >"$WORK/params.yaml"
sim --out "$WORK/both" --params "$WORK/params.yaml" --set forces.C_R=0.7 --set binn.A=12 ||
  shoal_fail "--params with two --set failed"
grep -qx "  C_R: 0.7" "$WORK/both/params.yaml" || shoal_fail "--params won over --set forces.C_R"
grep -qx "  A: 12" "$WORK/both/params.yaml" || shoal_fail "the second --set (binn.A=12) was not applied"

# The default value given explicitly is the same run, byte for byte.
sim --out "$WORK/same" --set "forces.C_R=$default_cr"
cmp -s "$WORK/base/summary.json" "$WORK/same/summary.json" ||
  shoal_fail "--set forces.C_R=$default_cr (the default) changed summary.json"
cmp -s "$WORK/base/trajectories.csv" "$WORK/same/trajectories.csv" ||
  shoal_fail "--set forces.C_R=$default_cr (the default) changed trajectories.csv"
shoal_pass "--set forces.C_R=$default_cr (the default) reproduces the run without --set"

# The paper's method: a rule switched off is accepted (it is off already), on is refused.
sim --out "$WORK/paper" --method paper --set rules.escape_no_return=false ||
  shoal_fail "--method paper --set rules.escape_no_return=false was refused"

core_expect_exit2 "unknown key" "^shoal-sim: --set binn\.nope=1: binn\.nope: unknown parameter" \
  --scenario "$scenario" --out "$WORK/r" --set binn.nope=1
core_expect_exit2 "value out of range" "^shoal-sim: --set binn\.A=-1: binn\.A: -1 is outside" \
  --scenario "$scenario" --out "$WORK/r" --set max_speed=1.2 --set binn.A=-1
core_expect_exit2 "wrong type" "^shoal-sim: --set max_speed=fast: max_speed: 'fast' is not a number" \
  --scenario "$scenario" --out "$WORK/r" --set max_speed=fast
core_expect_exit2 "no value" "^shoal-sim: --set max_speed: expected key=value" \
  --scenario "$scenario" --out "$WORK/r" --set max_speed
core_expect_exit2 "paper with a shoal rule" \
  "^shoal-sim: --set rules\.escape_no_return=true: --method paper: rules\.escape_no_return is on" \
  --scenario "$scenario" --out "$WORK/r" --method paper --set max_speed=1.2 --set rules.escape_no_return=true
[[ ! -e $WORK/r ]] || shoal_fail "a rejected --set still wrote $WORK/r"
shoal_pass "no run directory was written for a rejected --set"
